"""What a turn takes back, stops or sets down before the command that follows: the step just
taught ("No, lower." while teaching), the clarification of a task being shown ("undo that"), the
goal that runs ("No, the knife." while it grasps the cup), and what the one hand holds before a
grasp (`free_hand`)."""

from __future__ import annotations

from engine.language import acts, context, free_hand, known
from engine.language.context import Turn
from engine.wording.said import say
from schemas import events
from schemas.commands import Command
from schemas.references import ReferenceState
from schemas.terms import Predicate, Term, conjuncts


def taught_last(turn: Turn) -> bool:
    """Whether the speaker's last goal succeeded while an action is being taught (so it is its last step)."""
    goals = turn.state.goals
    learning = goals.learning
    if not learning or not learning[-1].steps:
        return False
    mine = [r for r in goals.records.values() if r.by == turn.speaker and r.announce != "now"]
    last = max(mine, key=lambda r: r.goal_id, default=None)
    return last is not None and last.status == "succeeded" and not (
        isinstance(last.goal, Predicate) and last.goal.name in acts.LEARNING_GOALS)


def forgets_the_step(turn: Turn, semantics: Term) -> bool:
    """'Forget that.' while an action is taught (and no task is being shown or taught by the
    task-learning subsystem, whose 'forget' drops an object from a task): take back the step."""
    if not (isinstance(semantics, Predicate) and semantics.name == "INSTRUCT" and semantics.arity == 3):
        return False
    core, *said = conjuncts(semantics.args[2])
    if not (isinstance(core, Predicate) and core.name == "forget" and core.arity == 1):
        return False
    if any(not (isinstance(p, Predicate) and p.name in ("activated", "familiar", "inFocus")) for p in said):
        return False  # "forget about the blue window" names an object
    if known.teaching_a_task(turn.state):
        return False
    return bool(turn.state.goals.learning)


def take_back_step(turn: Turn) -> None:
    """The goal manager takes back the step just taught."""
    turn.out.append(events.CommandUnderstood(cause=turn.seq, act="INSTRUCT", speaker=turn.speaker,
                                             command=Command(acts.UNDO_STEP)))


def showing_a_task(turn: Turn) -> bool:
    """Whether the task-learning subsystem is showing a task (its clarification dialogue)."""
    return known.task_execution(turn.state) is not None


def take_back_clarification(turn: Turn) -> None:
    """The task learner takes back the last clarification of the task it is showing."""
    turn.out.append(events.CommandUnderstood(cause=turn.seq, act="INSTRUCT", speaker=turn.speaker,
                                             command=Command(acts.UNDO_CLARIFICATION)))


def stop_what_it_corrects(turn: Turn) -> None:
    """'No, the knife.' said while the robot still grasps the cup it was asked for: the goal
    that runs is stopped first (and what waits behind it dropped), as "stop" would."""
    goals = turn.state.goals
    if goals.active is not None and goals.active.by == turn.speaker:
        turn.out.append(events.CommandUnderstood(cause=turn.seq, act="INSTRUCT", speaker=turn.speaker,
                                                 command=Command("stopActing")))


def put_down_first(turn: Turn, refs: ReferenceState, mark: int) -> None:
    """"Grab the block." "The red one." "No, I meant the blue one.": the robot has one hand, so
    when a command decided since `mark` asks for a grasp, what it holds is set down first and
    said, as the engine's own goal (never learned as a step) (`free_hand`)."""
    free_hand.put_down_first(turn.state, turn.settings.robot, turn.out, mark, context.entity(refs),
                             context.describer(turn, refs), lambda text: say(turn.seq, text, turn.speaker))
