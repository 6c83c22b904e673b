"""File formats: plan, simulated flight and CRTP mission JSON; MovingAI grid benchmarks."""
