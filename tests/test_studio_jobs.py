"""The studio's job registry without processes: which jobs it remembers."""

from __future__ import annotations

from petriplan.studio.jobs import MAX_JOBS, Job, Jobs


def _registry(n: int, ended: bool) -> Jobs:
    jobs = Jobs(spares=0)
    for i in range(n):
        job = Job(f"j{i}", "plan", {})
        job.ended = ended
        jobs.jobs[job.id] = job
    return jobs


def test_jobs_are_forgotten_only_beyond_the_limit_oldest_ended_first():
    below = _registry(MAX_JOBS - 1, ended=True)
    below._forget_old()
    assert len(below.jobs) == MAX_JOBS - 1  # a slice of -1 once dropped all but one
    over = _registry(MAX_JOBS + 3, ended=True)
    over._forget_old()
    assert list(over.jobs) == [f"j{i}" for i in range(3, MAX_JOBS + 3)]
    running = _registry(MAX_JOBS + 3, ended=False)
    running._forget_old()
    assert len(running.jobs) == MAX_JOBS + 3  # a running job is never forgotten
