"""petriplan: mission planning for robot teams on Petri-net models.

The pipeline (see ``docs/`` and the README)::

    Scenario --decompose()--> Decomposition --team_model()--> TeamModel
    planner(model, spec, options) --> Plan --> verify(scenario, spec, plan)

Import the stages from their sub-packages; this module stays light so that
``import petriplan`` is cheap.
"""

__version__ = "0.1.0"
