"""Fly planned waypoints and trajectories on Crazyflies (simulated or real) through cflib.

The cflib side of :mod:`petriplan.crtp`, in three modules this one gathers (import from
here: ``from petriplan.crtp.client import fly_waypoints``):

* :mod:`petriplan.crtp.cflib_link`: links with bounded waits (:func:`sync_crazyflie`,
  :class:`BoundedLink`), a swarm opened and closed in parallel, cflib's own output kept off
  the terminal (:func:`cflib_output_captured`);
* :mod:`petriplan.crtp.flight`: :func:`fly_waypoints` (the high-level commander's go-tos,
  synchronised segment by segment), :class:`FlightOptions`, :class:`FlightResult`;
* :mod:`petriplan.crtp.trajectories`: :func:`upload_trajectory` and
  :func:`fly_trajectories` (one uploaded trajectory per drone).

These are the only modules of :mod:`petriplan.crtp` that use cflib, and they import it
lazily, inside the functions: the server side never needs it.
"""

from __future__ import annotations

from petriplan.crtp.cflib_link import (
    BoundedLink,
    cflib_output_captured,
    link_failure_reason,
    sync_crazyflie,
)
from petriplan.crtp.flight import (
    DroneTrajectory,
    FlightOptions,
    FlightResult,
    fly_waypoints,
    minimum_separation_m,
)
from petriplan.crtp.trajectories import fly_trajectories, upload_trajectory

__all__ = [
    "FlightOptions",
    "DroneTrajectory",
    "FlightResult",
    "BoundedLink",
    "fly_waypoints",
    "fly_trajectories",
    "upload_trajectory",
    "sync_crazyflie",
    "minimum_separation_m",
    "cflib_output_captured",
    "link_failure_reason",
]
