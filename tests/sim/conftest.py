from tests.goals.conftest import run_session  # noqa: F401 - the sessions' fixture, shared with tests/goals
