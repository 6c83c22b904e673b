"""The studio: a local web app to draw a workspace, plan a mission and watch the team.

``petriplan studio [SCENARIO]`` serves it on 127.0.0.1 (:mod:`~petriplan.studio.command`).  It
is a front end like the command line and calls the same code: the plan's options go through
``petriplan plan``'s own parser and refusals (:mod:`~petriplan.studio.worker`), so a form
field the command line would refuse is refused with the same message.  Pieces:

* :mod:`~petriplan.studio.folder`: the one folder the studio reads and writes (names only,
  no paths: nothing outside it is ever touched);
* :mod:`~petriplan.studio.documents`: scenarios parsed, checked, saved; missions checked at
  their column; MovingAI maps imported;
* :mod:`~petriplan.studio.jobs`: plans, flights and renders run in worker processes, each
  cancellable by killing its process; :mod:`~petriplan.studio.worker` is what a worker runs;
* :mod:`~petriplan.studio.payload`: a result as the browser draws it;
* :mod:`~petriplan.studio.app`: the HTTP API (docs/studio.md) on Starlette.

The browser's code is built from ``web/`` with npm at development time and shipped, built, in
``petriplan/studio/static/``: a user needs neither npm nor the network.
"""
