"""The verifier: every plan is judged on the geometry before it is reported as a success.

* :func:`verify_paths` (:mod:`~petriplan.verify.boolean`): a Boolean mission on the robots'
  continuous paths (bodies of radius ``radius``, obstacles, regions entered or touched);
* :func:`verify_timed` (:mod:`~petriplan.verify.temporal`): a temporal mission on the team's
  word, read from the timed trajectories;
* :mod:`~petriplan.verify.regions`: the region geometry both share.
"""

from petriplan.verify.boolean import RobotVerdict, Verdict, robustly_true, verify_paths
from petriplan.verify.regions import REL_TOL
from petriplan.verify.temporal import (
    TemporalVerdict,
    mission_holds,
    observed_regions,
    team_word,
    verify_timed,
)

__all__ = [
    "REL_TOL",
    "RobotVerdict",
    "TemporalVerdict",
    "Verdict",
    "mission_holds",
    "observed_regions",
    "robustly_true",
    "team_word",
    "verify_paths",
    "verify_timed",
]
