"""Events: what the engine concluded, in the past tense. One tagged union, `Event`.

The events are the state: every projection other than intake and world is a fold of them,
so each carries the results its decider arrived at (a parse, the discourse memory after
resolving, a goal's execution stack, a learned script and the rule that named each of its
arguments, a task learner's state, a network's activation). Reading a journal needs no
parser, planner or data file; whether today's code would decide the same is what
`replay --check` tells.

A term travels as the tagged Structs of `schemas.terms` (a parse's meaning, what references
resolved to, a follow-up's command), a dialogue command as `schemas.commands.Command` (a declared
name and its arguments as terms), the task learner's relations as `schemas.tasks.Relation` and a
goal edit as `schemas.tasks.GoalEdit`. The goal manager's goals, conditions, observations and facts travel as terms and its bound steps as
`schemas.scripts.Step`, a person's claim as a term, a taught step's purpose as `schemas.execution.TaughtStep`,
the task learner's plan as `schemas.tasks.Plan`, the conditions of scripts and of a goal's execution, and
seed 001's carrying steps (the goal each submits) as terms; `tests/core/test_event_fields.py` names every field that holds words, names or ids. No field holds JSON text. A journal of an earlier schema version is read through
`replay.upcast`, which turns its records into these types.
Every event names the sequence number of the record that caused it (`cause`).
"""

from __future__ import annotations

from typing import Literal, Union

import msgspec

from schemas.commands import Command
from schemas.contexts import Carrying, Context, ContextTable, Disconnected, Goal, NetworkState, NotLearned, Sighting
from schemas.execution import Active, ConditionRole, Purpose
from schemas.references import ReferenceState
from schemas.scripts import IfElse, Node, Script, Step
from schemas.tasks import GoalEdit, LearningState as TaskLearning, Plan, Relation
from schemas.terms import Predicate, Term

ResolutionStatus = Literal["resolved", "ambiguous", "failed"]
Announce = Literal["on_success", "now", "never"]
Settled = Literal["observed", "recorded", "assumed", "computed"]  # how a condition was settled
ObservationMode = Literal["now", "until", "while"]
FailureCode = Literal[
    "", "not_an_action", "unknown_action", "unknown_reference", "precondition", "overall_violated",
    "effect_not_observed", "action_failed", "timeout", "adapter_gone", "bad_operator", "runaway", "learning",
    "cancelled",
]
ArgumentRule = Literal["known", "agent", "input", "constant"]  # Table 3, for each argument of a learned step


class Base(msgspec.Struct, frozen=True, tag_field="kind", forbid_unknown_fields=True, omit_defaults=True, gc=False):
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
    observers: tuple[Predicate, ...]  # the facts it observes, as patterns: touching(?x,?y)


class AdapterWithdrawn(Base, tag="adapter_withdrawn"):
    adapter: str
    primitives: tuple[str, ...] = ()
    observers: tuple[Predicate, ...] = ()


# --- language ----------------------------------------------------------------------------
class UtteranceParsed(Base, tag="utterance_parsed"):
    """An utterance parsed: `semantics` is its meaning, one term per command in the order said
    ("grab it and then look up": two; version 2 wrote their text forms joined by " ; ")."""

    speaker: str
    text: str
    ok: bool
    semantics: tuple[Term, ...] = ()
    error: str = ""
    inferred_verbs: tuple[str, ...] = ()
    unknown_words: tuple[str, ...] = ()


class SentencesLeft(Base, tag="sentences_left"):
    """The sentences of one utterance after the one just decided ("There is a block in the middle.
    Pick it up."): each is its own turn, in the order said, the first decided next, on the state the
    turns before it left (engine/language/sentences.py)."""

    speaker: str
    sentences: tuple[str, ...]


class ReferencesResolved(Base, tag="references_resolved"):
    """The references of a parsed utterance resolved; `memory` is the discourse memory after
    it (entities created, focus, a pending question), without the vision consultant's percepts."""

    status: ResolutionStatus
    semantics: Term | None = None  # the act with its references bound (version 3: its text form)
    bindings: dict[str, str] = {}
    hypothesised: tuple[str, ...] = ()
    question: str = ""
    reason: str = ""
    memory: ReferenceState = ReferenceState()


WordJudgement = Literal["named", "suggested", "ignored"]


class WordJudged(Base, tag="word_judged"):
    """What the language decider made of a word it could not use as said. `named`: a word it
    does not know and does not take for a verb ("qwerty": said so). `suggested`: a verb close
    to the known `action` ("pick" for pick up, "grabb" for grab): it asked whether the utterance
    `reworded` was meant; or a noun close to a kind the scene has ("mug" for cup): it asked
    whether `command`, the noun renamed, was meant. `ignored`: a direction, degree or manner the
    action does not take ("quickly"): `command` was carried out without it. (Version 8 and before:
    `command` held the command's text, or the words reworded.)"""

    word: str
    judged: WordJudgement
    action: str = ""
    command: Term | None = None  # moveObject(self,object_0,up), as the core of what was understood
    reworded: str = ""  # the words asked about: "pick up the knife"


FollowUpWay = Literal["repeat", "redirect", "correction"]


ClaimJudgement = Literal["agreed", "corrected", "believed"]


class ClaimJudged(Base, tag="claim_judged"):
    """A person's statement about the world ("the cup is on the plate"), as the robot judged it:
    agreed or corrected by what it sees, or, what it cannot see for itself, taken as a belief."""

    speaker: str
    claim: Term  # resolved: related(on,object_0,object_1), hasProperty(object_0,clean), there(2,block,next_to_plate)
    judged: ClaimJudgement
    seen: str = ""  # what the robot believes instead, in words, when it corrected the claim


class FollowUpResolved(Base, tag="follow_up_resolved"):
    """An utterance that goes on from the last command (engine/dialogue/followups.py), one `way`:
    `repeat` ("More.", "A bit further."), `redirect` ("Higher.", "Now to the left."), `correction`
    ("Actually, the cup."). `command`: the full command it stands for ("" when there was
    nothing to go on from, and `reason` says why; version 3: its text form); `follows`: the goal id
    it goes on from (0: none)."""

    way: FollowUpWay
    command: Term | None = None
    follows: int = 0
    reason: str = ""


class ReferenceGrounded(Base, tag="reference_grounded"):
    ref: str
    entity: str


class CommandUnderstood(Base, tag="command_understood"):
    """A dialogue command (or a question, a statement) for the subsystem that declares its name
    (`schemas.commands`): `command` is its name and arguments, `forget(object_3)` or `moveOn`,
    and the registry routes it by that name (version 3: a term; version 2: its text form)."""

    act: str
    speaker: str
    command: Command


class Said(Base, tag="said"):
    text: str
    to: str = ""


# --- goals and execution -----------------------------------------------------------------
class GoalSubmitted(Base, tag="goal_submitted"):
    """A goal for the goal manager; its id is this event's sequence number."""

    goal: Term
    by: str
    announce: Announce = "on_success"  # when the robot says "Ok."
    requester: str = ""  # the subsystem that asked ("" for the dialogue), to follow its own goals
    purpose: Purpose = ""  # the requester's tag ("carry"), a tele-operation's (its tutor), a taught step's


class GoalProgressed(Base, tag="goal_progressed"):
    """A snapshot (see `SNAPSHOTS`): the goal manager's execution after a transition: the
    running goal's stack of frames and what it waits on (None once it ended), the goals queued
    behind it, the next request id."""

    goal_id: int
    active: Active | None = None
    queued: tuple[int, ...] = ()
    next_request: int = 1


class ActionSelected(Base, tag="action_selected"):
    goal_id: int
    frame: int  # execution frame id (sequence number of this event's cause chain root)
    action: Step  # the bound action: its actor, name and argument values
    script: str  # the script's name, or "" for a primitive


class ConditionChecked(Base, tag="condition_checked"):
    goal_id: int
    condition: Term  # as grounded (or as bound, when a reference is not grounded)
    role: ConditionRole
    holds: bool
    how: Settled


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
    predicate: Term  # grounded: holding(self,object_0), not(touching(human,plate))
    mode: ObservationMode
    deadline_ns: int


class ObservationCancelled(Base, tag="observation_cancelled"):
    request_id: int
    reason: str


class ActionCancelled(Base, tag="action_cancelled"):
    request_id: int
    reason: str


class StepSucceeded(Base, tag="step_succeeded"):
    goal_id: int
    step: Step  # bound: its actor, name and argument values
    observed: bool  # the world reported it (the robot's own primitive, or an observer saw each effect); else assumed


class StepFailed(Base, tag="step_failed"):
    goal_id: int
    step: Step
    reason: str


class GoalSucceeded(Base, tag="goal_succeeded"):
    goal_id: int


class GoalFailed(Base, tag="goal_failed"):
    goal_id: int
    reason: str  # what the robot says
    code: FailureCode = ""


class FactsChanged(Base, tag="facts_changed"):
    added: tuple[Term, ...] = ()  # facts, grounded: holding(self,object_0)
    removed: tuple[Term, ...] = ()
    how: Literal["observed", "assumed"] = "observed"


class GoalCancelRequested(Base, tag="goal_cancel_requested"):
    """The subsystem that submitted a goal (`requester`, as in its goal_submitted) cuts it short:
    the goal manager cancels it as "stop" does (what it left running is cancelled, the adapter
    stops at its next tick, the goal ends as cancelled), or leaves it be when it no longer runs
    or waits."""

    goal_id: int
    requester: str
    reason: str = ""


class PlacementChosen(Base, tag="placement_chosen"):
    """Where a goal puts an object (engine.goals.placing): the point found for `relation` to
    `reference` with the relation models and Nelder-Mead, in the scene frame, and whether the
    relation holds there by the model. `side`: the agent whose left, right, front it took."""

    goal_id: int
    object: str
    reference: str
    relation: str
    position: tuple[float, float, float]
    satisfied: bool
    side: str = ""
    scale: float = 1.0  # a degree word's scale of the move ("a bit": 0.5)


class GoalStopped(Base, tag="goal_stopped"):
    """The teacher stopped a goal ("stop", "wait"): its frames as they were when it stopped, so
    "continue" goes on from the step it was in rather than from the first."""

    goal_id: int
    active: Active


# --- learning ----------------------------------------------------------------------------
class LearningStarted(Base, tag="learning_started"):
    name: str
    args: tuple[str, ...]  # the bound values of the goal's arguments
    depth: int


class NamedArgument(msgspec.Struct, frozen=True, forbid_unknown_fields=True, omit_defaults=True, gc=False):
    """How one argument of a learned step was written (Table 3): the value seen, the name it got."""

    value: str
    written: str
    rule: ArgumentRule
    fresh: bool = False  # the step's parameter name was taken by another value: a new ?var_N


class StepLearned(Base, tag="step_learned"):
    name: str  # the action being learned
    definition: Step  # the step as the script has it: ?actor.graspObject(?object)
    args: tuple[str, ...]  # the learning state's argument names after this step
    bindings: dict[str, str] = {}  # argument name -> value seen while learning
    names: tuple[tuple[str, str], ...] = ()  # (argument name, value) in the order they were met
    arguments: tuple[NamedArgument, ...] = ()  # actor first, then each argument


class ActionLearned(Base, tag="action_learned"):
    name: str
    definition: Script
    replaced: bool = False  # an action of that name was known and is replaced


class ActionsLoaded(Base, tag="actions_loaded"):
    """Learned actions taken from a knowledge input (a file, another robot)."""

    origin: str
    definitions: tuple[Script, ...] = ()


class LearningAbandoned(Base, tag="learning_abandoned"):
    name: str
    reason: str


class StepRetracted(Base, tag="step_retracted"):
    """The teacher took back the last step taught ("undo that"); the learning state's names after it."""

    name: str  # the action being learned
    step: Node  # the step taken back, as the script had it
    names: tuple[tuple[str, str], ...] = ()  # (argument name, value) still in use


# --- lessons: steps taught with a condition (the lessons helper's block) --------------------
class ConditionalStepLearned(Base, tag="conditional_step_learned"):
    """A step of the action being learned that runs only when a condition holds, as people teach
    it: "The goal is that the cup is on the plate." (a goal: the step that reaches it, done when
    the goal does not hold yet) or "If the cup is on the plate, then pick it up." (the step, done
    when the condition holds). The condition is checked each time the learned action is used."""

    name: str  # the action being learned
    taught_as: Literal["goal", "if"]
    definition: IfElse  # the step under its condition: if not(related(on,?object,the_white_plate)) ...
    names: tuple[tuple[str, str], ...] = ()  # (argument name, value) in the order they were met
    done: bool = True  # whether the step was done while it was taught (its condition held then)
    by: str = ""  # who taught it (the robot says it back to them)


class ActionForgotten(Base, tag="action_forgotten"):
    """A learned action retracted ("forget how to wave"): it is no longer known."""

    name: str
    script: Script | None = None  # the script forgotten (the journal keeps what was lost)


# --- task transparency (seed 002): the teaching dialogue of its table 1 -------------------
class TaskStarted(Base, tag="task_started"):
    task: str
    objects: tuple[str, ...] = ()


class TaskMoveBegun(Base, tag="task_move_begun"):
    task: str
    move: int


class TaskMoveObserved(Base, tag="task_move_observed"):
    """A move action segmented: the object of attention and the relations it ended in."""

    task: str
    object: str
    objectives: tuple[Relation, ...] = ()
    displacement: float = 0.0
    moved: tuple[str, ...] = ()


class TaskDemonstrationEnded(Base, tag="task_demonstration_ended"):
    task: str
    demonstrations: int
    changed: tuple[Relation, ...] = ()
    goal: tuple[Relation, ...] = ()
    plan: Plan | None = None  # the plan learned after this demonstration (version 5: its indented text)
    # Algorithm 4.1 throws out what this demonstration contradicts: the goal relations it
    # dropped, and the moves left with no objective (so no longer in the plan).
    dropped: tuple[Relation, ...] = ()
    lost_moves: tuple[str, ...] = ()


class TaskDemonstrationRepeated(Base, tag="task_demonstration_repeated"):
    task: str
    demonstration: int


class TaskExecutionStarted(Base, tag="task_execution_started"):
    task: str
    order: tuple[str, ...] = ()
    goal: tuple[Relation, ...] = ()


class TaskActionShown(Base, tag="task_action_shown"):
    task: str
    index: int
    object: str
    objectives: tuple[Relation, ...] = ()


class TaskPlacementChosen(Base, tag="task_placement_chosen"):
    """Where the robot points: found by Nelder-Mead over the relation models."""

    task: str
    object: str
    position: tuple[float, float, float]
    satisfied: tuple[Relation, ...] = ()
    unsatisfied: tuple[Relation, ...] = ()


class TaskGoalClarified(Base, tag="task_goal_clarified"):
    task: str
    object: str
    edit: GoalEdit  # forget(o) | also_consider(rel(a,b)) | only_consider(o); version 2: its text form
    clarification: int
    before: tuple[Relation, ...] = ()
    after: tuple[Relation, ...] = ()
    goal: tuple[Relation, ...] = ()
    retracted: bool = False  # "no, not that one": `edit` is the clarification taken back (version 2: "retract(...)")


class TaskActionDone(Base, tag="task_action_done"):
    task: str
    index: int
    object: str


class TaskExecutionFinished(Base, tag="task_execution_finished"):
    task: str
    goal: tuple[Relation, ...] = ()


class TaskCommandRefused(Base, tag="task_command_refused"):
    command: Command  # version 3: its text form
    reason: str
    mode: str


class TaskLearnerUpdated(Base, tag="task_learner_updated"):
    """A snapshot (see `SNAPSHOTS`): the task learner's state after a command, what the `tasks`
    projection holds."""

    learning: TaskLearning
    pointed: tuple[float, float, float] | None = None


# --- contexts (seed 001): demonstrations, context learning, goal selection ------------------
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
    """Contexts learned by one-way ANOVA over the demonstrations (seed 001, equations 1-12),
    with each learned context's table (`ContextTable`: its rows per node; version 2 carried
    them as JSON text)."""

    goals: tuple[str, ...] = ()
    contexts: tuple[str, ...] = ()
    disconnected: tuple[Disconnected, ...] = ()  # every node the F test disconnected
    tables: tuple[ContextTable, ...] = ()
    learned: tuple[Context, ...] = ()
    sequences: tuple[Goal, ...] = ()  # each learned goal as its contexts in order
    # Each demonstrated goal that could not be learned, with why (a goal shown once, demonstrations
    # that disagree, a context shown once). Added later; old journals: ().
    not_learned: tuple[NotLearned, ...] = ()


class GoalSelected(Base, tag="goal_selected"):
    """A learned goal was selected, explicitly (asked for) or implicitly (by activation); the
    contexts still to run, and the leading ones skipped because their conditions already hold."""

    goal: str = ""
    explicit: bool = True
    by: str = ""
    contexts: tuple[str, ...] = ()
    pending: tuple[str, ...] = ()
    skipped: tuple[str, ...] = ()
    scores: dict[str, float] = {}  # goal -> score (implicit selection; version 2: JSON text)
    network: NetworkState | None = None  # the network after priming (implicit selection)
    names: tuple[str, ...] = ()  # the network's node names, when new (see NetworkActivated)


class NetworkActivated(Base, tag="network_activated"):
    """One RFID read-out spread through the semantic network; while a context is being
    demonstrated, the activation is also one sample of it.

    `names`: the network's node names in network order, which `network.nodes` (and every
    sample) index, given by the first network of a session and whenever they change (a resumed
    journal and another network file); () means the same as before. The journal names its
    nodes itself, so it reads the same when the network file changes."""

    network: NetworkState
    robot: tuple[float, float] = (0.0, 0.0)
    sightings: tuple[Sighting, ...] = ()
    names: tuple[str, ...] = ()


class ContextNamed(Base, tag="context_named"):
    """The tutor named the context the next tele-operation command starts."""

    name: str


class Teleoperated(Base, tag="teleoperated"):
    """A tele-operation command taken: what the gripper holds after it. Added later (old journals
    read with the defaults): `released`, what a release let go of; `undoes`, a wrong step this
    command took back ("release of Stone1": gripping again what was let go of during a move), which
    continues the context in progress rather than beginning one."""

    primitive: str
    holding: str | None = None
    released: str | None = None
    undoes: str = ""


class HoldingBelieved(Base, tag="holding_believed"):
    """What the seed 001 robot believes its gripper holds, after an observation."""

    holding: str | None = None


class ContextStarted(Base, tag="context_started"):
    goal: str
    context: str
    action: str
    attention: str | None = None


class ContextStepChosen(Base, tag="context_step_chosen"):
    goal: str
    context: str
    phase: str
    object: str
    step: Term  # the goal-manager goal it submits


class ContextDone(Base, tag="context_done"):
    goal: str
    context: str


class CarryingDone(Base, tag="carrying_done"):
    goal: str
    done: tuple[str, ...] = ()


class CarryingAbandoned(Base, tag="carrying_abandoned"):
    goal: str
    context: str
    reason: str


class CarryingUpdated(Base, tag="carrying_updated"):
    """The goal being carried out after a transition (None: it ended)."""

    carrying: Carrying | None = None


class ContextChecked(Base, tag="context_checked"):
    """The running context's conditions, re-checked at a read-out of the reader, came out
    differently from the last check: whether its effect already holds (`satisfied`), whether the
    gripper is as its action needs (`gripper_ok`), and the object of attention now ("" none)."""

    goal: str
    context: str
    satisfied: bool = False
    gripper_ok: bool = True
    attention: str = ""


PreemptedBecause = Literal["effect_holds", "attention_gone", "attention_found", "other_goal"]


class ContextPreempted(Base, tag="context_preempted"):
    """The running context's step (goal-manager goal `goal_id`) is cut short: its effect already
    holds, its object of attention is gone, an object of attention turned up while strolling, or
    another goal's context is to run now (`next_goal`, asked for explicitly). A
    goal_cancel_requested follows; when the goal ends cancelled, the next context is chosen."""

    goal: str
    context: str
    step: Term  # the goal-manager goal cut short
    goal_id: int
    because: PreemptedBecause
    attention: str = ""  # the object of attention now ("" none)
    next_goal: str = ""  # the goal carried out instead (because other_goal)


# --- what a person tells the robot (the statements helper's block: rules and ownership) ----------
class RuleKept(Base, tag="rule_kept"):
    """A prohibition a person said ("don't use the cup", "never put anything on the plate", "don't
    break anything"), kept until lifted: the robot respects it when it takes a request. `action`:
    the verb's action name (use, graspObject, putObject, break); `args`: its arguments after the
    actor, object ids where a thing was named, `anything` where none was ("anything"), the
    relation's name for a placement; `said`: the rule in the robot's words ("use the blue cup")."""

    speaker: str
    action: str
    args: tuple[str, ...] = ()
    said: str = ""


class RuleLifted(Base, tag="rule_lifted"):
    """A rule lifted by a person ("you may use the cup again"): `rule` is the seq of its `rule_kept`."""

    speaker: str
    rule: int
    said: str = ""


class OwnerTold(Base, tag="owner_told"):
    """Whose things are: a person said so ("the blue cup is mine", "I own the blocks which are not
    red"); the robot cannot check it, keeps it, and uses it ("give me my cup"). `objects`: object ids."""

    speaker: str
    owner: str
    objects: tuple[str, ...]


# ---- naming (issue 27: people extend the robot's vocabulary by talking) -------------------------
class ThingNamed(Base, tag="thing_named"):
    """The person gave a thing a name ("Call the biggest block 'superblock'.", "Shelf B is the
    top right one."): `name` (lower case, as said) now means `entity` in any later command.
    `confirmed` False: the name already meant `replaced` and the robot asked whether to move it;
    a "yes" next confirms it (a second event, confirmed), anything else leaves the name as it was."""

    name: str
    entity: str
    speaker: str = ""
    confirmed: bool = True
    replaced: str = ""  # the entity the name meant before ("" none)


WordKind = Literal["colour", "relation", "shape", "kind"]


class WordTaught(Base, tag="word_taught"):
    """The person said what kind of word a new word is ("Mauve is a colour.", "In-a-row is a
    relation.", "A widget is a kind of block."): `word_kind`, and for a kind of thing the type it is
    a kind of (`of`)."""

    word: str
    word_kind: WordKind
    of: str = ""
    speaker: str = ""


Event = Union[
    InputRejected,
    AdapterJoined,
    AdapterWithdrawn,
    UtteranceParsed,
    SentencesLeft,
    ReferencesResolved,
    ReferenceGrounded,
    CommandUnderstood,
    Said,
    GoalSubmitted,
    GoalProgressed,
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
    GoalCancelRequested,
    PlacementChosen,
    GoalStopped,
    LearningStarted,
    StepLearned,
    ActionLearned,
    ActionsLoaded,
    LearningAbandoned,
    StepRetracted,
    ConditionalStepLearned,
    ActionForgotten,
    TaskStarted,
    TaskMoveBegun,
    TaskMoveObserved,
    TaskDemonstrationEnded,
    TaskDemonstrationRepeated,
    TaskExecutionStarted,
    TaskActionShown,
    TaskPlacementChosen,
    TaskGoalClarified,
    TaskActionDone,
    TaskExecutionFinished,
    TaskCommandRefused,
    TaskLearnerUpdated,
    DemonstrationStarted,
    ContextDemonstrated,
    DemonstrationRecorded,
    ContextsLearned,
    GoalSelected,
    NetworkActivated,
    ContextNamed,
    Teleoperated,
    HoldingBelieved,
    ContextStarted,
    ContextStepChosen,
    ContextDone,
    CarryingDone,
    CarryingAbandoned,
    CarryingUpdated,
    ContextChecked,
    ContextPreempted,
    WordJudged,
    FollowUpResolved,
    ClaimJudged,
    RuleKept,
    RuleLifted,
    OwnerTold,
    ThingNamed,
    WordTaught,
]
EVENT_TYPES: tuple[type, ...] = Event.__args__
EVENT_KINDS: tuple[str, ...] = tuple(t.__struct_config__.tag for t in EVENT_TYPES)

# Every event type is either folded by a projection or declared here as log-only: it records a
# step for the log (`log`, `explain`, the viewers), and a decider may take it as it happens, but
# no projection's value depends on it, because another event carries the state it leads to.
# tests/core/test_event_coverage.py fails on an event in neither set (or in both).
LOG_ONLY: frozenset[type] = frozenset({
    InputRejected, AdapterJoined,  # acceptance: the world folds the capabilities input itself
    CommandUnderstood, Said,  # deciders take a command as it comes; what the robot says is output
    SentencesLeft,  # the language decider takes the rest of an utterance as the next turn
    # the steps of executing a goal: the execution they lead to travels in `goal_progressed`
    ConditionChecked, ObservationCancelled, ActionCancelled, StepSucceeded, StepFailed,
    GoalCancelRequested,
    # the task learner's transitions (seed 002): the learner they lead to travels in `task_learner_updated`
    TaskStarted, TaskMoveBegun, TaskMoveObserved, TaskDemonstrationEnded, TaskDemonstrationRepeated,
    TaskExecutionStarted, TaskActionShown, TaskPlacementChosen, TaskActionDone, TaskExecutionFinished,
    # carrying out a seed-001 goal: the goal being carried out travels in `carrying_updated`
    ContextStarted, ContextStepChosen, ContextDone, CarryingDone, CarryingAbandoned,
})

# Whole-state events kept as snapshots, by name and type: their fold takes the value the event
# carries as it is (the transitions that led to it are log-only, above).
SNAPSHOTS: dict[str, type] = {
    "task_learner_updated": TaskLearnerUpdated,  # the `tasks` projection
    "goal_progressed": GoalProgressed,  # the running goal's execution, in the `goals` projection
}


def kind_of(event: Base) -> str:
    return event.__struct_config__.tag
