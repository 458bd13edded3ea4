
import pytest

from adapters.session_script import parse_script
from engine import app, views
from engine.cli import session
from engine.settings import Settings
from replay.check import check
from replay.reader import read_journal


class Session:
    """A finished session: what was said, the journal, the projections at its end."""

    def __init__(self, outcome) -> None:
        self.result = outcome.result
        self.log = outcome.log
        self.read = read_journal(outcome.log)
        self.state = views.state_json(app.fold_entries(self.read.entries))

    @property
    def replies(self) -> list[str]:
        return [line.split(": ", 1)[1] for line in self.result.transcript if line.startswith("robot: ")]

    def action(self, name: str) -> dict:
        return next(a for a in self.state["actions"] if a["name"] == name)

    def events(self, kind: str) -> list:
        return [e for e in self.read.entries if not e.is_input and e.record.__struct_config__.tag == kind]

    def replays_exactly(self) -> bool:
        return check(self.read.entries, self.read.metadata).divergence is None


@pytest.fixture
def run_session(tmp_path):
    counter = iter(range(1000))

    def run(text: str, physics: bool = False, knowledge=None, settings: Settings = Settings()) -> Session:
        log = tmp_path / f"session-{next(counter)}"
        outcome = session.run_local("handover", parse_script(text), log, settings, knowledge=knowledge, physics=physics)
        return Session(outcome)

    return run
