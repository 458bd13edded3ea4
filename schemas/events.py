"""Events: what the engine concluded, in the past tense. One tagged union, `Event`.

Terms travel in their text form (see `schemas.terms`), so a journal reads as it is.
Every event names the sequence number of the record that caused it (`cause`).
"""

from __future__ import annotations

from typing import Union

import msgspec


class Base(msgspec.Struct, frozen=True, tag_field="kind", forbid_unknown_fields=True, gc=False):
    cause: int  # sequence number of the input or event this one answers


# --- acceptance --------------------------------------------------------------------------
class InputRejected(Base, tag="input_rejected"):
    source: str
    key: str
    reason: str
    preview: str = ""  # the first bytes of what arrived, escaped


class AdapterJoined(Base, tag="adapter_joined"):
    adapter: str
    primitives: tuple[str, ...]
    observers: tuple[str, ...]


class AdapterWithdrawn(Base, tag="adapter_withdrawn"):
    adapter: str
    primitives: tuple[str, ...] = ()
    observers: tuple[str, ...] = ()


# --- language ----------------------------------------------------------------------------
class UtteranceParsed(Base, tag="utterance_parsed"):
    speaker: str
    text: str
    ok: bool
    semantics: str = ""
    error: str = ""
    inferred_verbs: tuple[str, ...] = ()


class ReferencesResolved(Base, tag="references_resolved"):
    status: str  # resolved | ambiguous | failed
    semantics: str = ""
    bindings: dict[str, str] = {}
    hypothesised: tuple[str, ...] = ()
    question: str = ""
    reason: str = ""


class ReferenceGrounded(Base, tag="reference_grounded"):
    ref: str
    entity: str


class CommandUnderstood(Base, tag="command_understood"):
    """A dialogue command for a subsystem other than the goal manager (tasks, contexts)."""

    act: str
    speaker: str
    command: str


class Said(Base, tag="said"):
    text: str
    to: str = ""


# --- goals and execution -----------------------------------------------------------------
class GoalSubmitted(Base, tag="goal_submitted"):
    """A goal for the goal manager; its id is this event's sequence number."""

    goal: str
    by: str
    announce: str = "on_success"  # when the robot says "Ok.": on_success | now | never


class ActionSelected(Base, tag="action_selected"):
    goal_id: int
    frame: int  # execution frame id (sequence number of this event's cause chain root)
    action: str  # the bound action term
    script: str  # the script's name, or "" for a primitive


class ConditionChecked(Base, tag="condition_checked"):
    goal_id: int
    condition: str
    role: str  # pre | overall | effect
    holds: bool
    how: str  # observed | recorded | assumed


class ActionRequested(Base, tag="action_requested"):
    request_id: int
    goal_id: int
    adapter: str
    actor: str
    name: str
    args: tuple[str, ...]


class ObservationRequested(Base, tag="observation_requested"):
    """mode 'now': answer at once; 'until': answer when it holds, or False at the deadline;
    'while': answer False as soon as it stops holding (an overall condition)."""

    request_id: int
    goal_id: int
    adapter: str
    predicate: str
    mode: str
    deadline_ns: int


class ObservationCancelled(Base, tag="observation_cancelled"):
    request_id: int
    reason: str


class ActionCancelled(Base, tag="action_cancelled"):
    request_id: int
    reason: str


class StepSucceeded(Base, tag="step_succeeded"):
    goal_id: int
    step: str  # actor.name(args), bound
    observed: bool


class StepFailed(Base, tag="step_failed"):
    goal_id: int
    step: str
    reason: str


class GoalSucceeded(Base, tag="goal_succeeded"):
    goal_id: int


class GoalFailed(Base, tag="goal_failed"):
    goal_id: int
    reason: str  # what the robot says
    code: str = ""  # unknown_action | precondition | effect_not_observed | action_failed | timeout | adapter_gone | ...


class FactsChanged(Base, tag="facts_changed"):
    added: tuple[str, ...] = ()
    removed: tuple[str, ...] = ()
    how: str = "observed"  # observed | assumed


# --- learning ----------------------------------------------------------------------------
class LearningStarted(Base, tag="learning_started"):
    name: str
    args: tuple[str, ...]  # the bound values of the goal's arguments
    depth: int


class StepLearned(Base, tag="step_learned"):
    name: str  # the action being learned
    step: str  # in script form: ?actor.graspObject(?object)
    args: tuple[str, ...]  # the learning state's argument names after this step
    bindings: dict[str, str] = {}  # argument name -> value seen while learning


class ActionLearned(Base, tag="action_learned"):
    name: str
    script: str  # the whole script in its text form


class LearningAbandoned(Base, tag="learning_abandoned"):
    name: str
    reason: str


# --- task transparency, contexts: carried as data, decided in their subsystems -----------
class SubsystemChanged(Base, tag="subsystem_changed"):
    """A subsystem's own transition, with its payload as deterministic JSON text."""

    subsystem: str
    change: str
    payload: str = "{}"


# --- contexts (seed 001): demonstrations, context learning, goal selection ------------------
# Numbers travel inside JSON text (`tables`, `scores`), so events keep no float fields.
class DemonstrationStarted(Base, tag="demonstration_started"):
    """The tutor began tele-operating a demonstration of a goal (its `number`-th)."""

    goal: str = ""
    number: int = 0
    by: str = ""


class ContextDemonstrated(Base, tag="context_demonstrated"):
    """A tele-operation command was recognised as a new action: a context of the demonstration began."""

    goal: str = ""
    context: str = ""
    action: str = ""
    primitive: str = ""


class DemonstrationRecorded(Base, tag="demonstration_recorded"):
    """A demonstration ended; its contexts in order, with the number of sensor samples of each."""

    goal: str = ""
    number: int = 0
    contexts: tuple[str, ...] = ()
    samples: tuple[int, ...] = ()


class ContextsLearned(Base, tag="contexts_learned"):
    """Contexts learned by one-way ANOVA over the demonstrations (seed 001, equations 1-12).

    `tables` is JSON text: per context its goal, action, object of attention, samples per
    demonstration, critical F and one row per node (BG, WG, T, BDF, WDF, TDF, F, F_crit, kept,
    weight; an F of "inf" means no spread within demonstrations)."""

    goals: tuple[str, ...] = ()
    contexts: tuple[str, ...] = ()
    disconnected: tuple[str, ...] = ()  # "context: node" for every node the F test disconnected
    tables: str = "[]"


class GoalSelected(Base, tag="goal_selected"):
    """A learned goal was selected, explicitly (asked for) or implicitly (by activation); the
    contexts still to run, and the leading ones skipped because their conditions already hold."""

    goal: str = ""
    explicit: bool = True
    by: str = ""
    contexts: tuple[str, ...] = ()
    pending: tuple[str, ...] = ()
    skipped: tuple[str, ...] = ()
    scores: str = "{}"  # JSON text: goal -> score (implicit selection)


Event = Union[
    InputRejected,
    AdapterJoined,
    AdapterWithdrawn,
    UtteranceParsed,
    ReferencesResolved,
    ReferenceGrounded,
    CommandUnderstood,
    Said,
    GoalSubmitted,
    ActionSelected,
    ConditionChecked,
    ActionRequested,
    ObservationRequested,
    ObservationCancelled,
    ActionCancelled,
    StepSucceeded,
    StepFailed,
    GoalSucceeded,
    GoalFailed,
    FactsChanged,
    LearningStarted,
    StepLearned,
    ActionLearned,
    LearningAbandoned,
    SubsystemChanged,
    DemonstrationStarted,
    ContextDemonstrated,
    DemonstrationRecorded,
    ContextsLearned,
    GoalSelected,
]
EVENT_TYPES: tuple[type, ...] = Event.__args__
EVENT_KINDS: tuple[str, ...] = tuple(t.__struct_config__.tag for t in EVENT_TYPES)


def kind_of(event: Base) -> str:
    return event.__struct_config__.tag
