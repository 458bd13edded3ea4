"""A lesson as a person closes and nests it: "done", "that's all", "that's how you do it" end
the lesson that is open; a lesson begun inside another says so, unless it teaches the step the
robot just said it did not know (the seed's own nesting: "Pick up the knife." "Sorry, I do not
know how to do that." "I will teach you how to pick up the knife.")."""

from __future__ import annotations

from engine.language import acts, closings, known
from engine.wording import generate, lesson_words
from schemas.terms import Constant, Predicate, Term

END_LESSON = "endLesson"  # the lexicon's "that's all", "that's how you do it", "and that's it"
CANCEL = "cancelActing"  # the goal manager's command that abandons the lesson open
MOVE_ON = "moveOn"  # the task learner's "done", "I did that" (engine/transparency)


def closes_in_words(state, words: list[str]) -> bool:
    """Whether the words end a lesson as people end one; never while the task learner is taught
    or shows a task (its "done" is its own)."""
    if known.teaching_a_task(state):
        return False
    return closings.closes(words)


def closing_parse(state, parsed, text: str, speaker: str, robot_name: str):
    """The parse of a lesson's end the grammar does not take as one ("That's the end of the
    lesson."), or None: an utterance that parses as a lesson's end already is left as it is."""
    if acts.core_name(parsed.semantics) in (END_LESSON, MOVE_ON, acts.LEARNING_GOALS[1]):
        return None
    if parsed.ok and not _action_lesson_open(state):  # with no lesson open, only what did not parse is read again
        return None
    from engine.nlu import lexicon, utterances  # the parser's data, for deciding only

    words = [w for w in utterances.words(text, lexicon.load()) if w != robot_name.lower()]
    if not closes_in_words(state, words):
        return None
    import msgspec

    ended = Predicate("INSTRUCT", (Constant(speaker), Constant("self"), Constant(END_LESSON)))
    return msgspec.structs.replace(parsed, ok=True, semantics=ended, parts=[], error="", unknown_words=[],
                                   inferred_verbs=[], understood="")


def closes(state, semantics: Term) -> bool:
    """Whether the instruction ends a lesson in a person's words (not naming the action)."""
    name = acts.core_name(semantics)
    if name == END_LESSON:
        return True
    return name == MOVE_ON and _action_lesson_open(state) and not known.teaching_a_task(state)


def closing(state, semantics: Predicate) -> Term | None:
    """'That's all.': endActionLearning of the lesson open, as if its action had been named;
    None when no action is being taught. A lesson shown no steps, with nothing running, is
    closed as the person says it is over: abandoned, with nothing learned and nothing lost (the
    action it would have replaced stays as it was)."""
    if not _action_lesson_open(state):
        return None
    goals = state.goals
    top = goals.learning[-1]
    if not top.steps and goals.active is None and not goals.queued:
        return Predicate("INSTRUCT", semantics.args[:2] + (Constant(CANCEL),))
    action = Predicate(top.name, tuple(Constant(v) for v in top.inputs))
    return Predicate("INSTRUCT", semantics.args[:2] + (Predicate(acts.LEARNING_GOALS[1], (action,)),))


def nested_note(state, semantics: Term, speaker: str) -> str | None:
    """'I will learn how to pick up as a step of pass.' for a lesson begun while another is open,
    unless it teaches the step just refused as unknown (that step is what is being taught)."""
    core = acts.core(semantics)
    if core is None or core.name != acts.LEARNING_GOALS[0] or not core.args or not isinstance(core.args[0], Predicate):
        return None
    learning = state.goals.learning
    if not learning:
        return None
    inner = core.args[0].name
    if _just_refused(state, speaker, inner):
        return None
    return generate.nested_lesson(generate.verb(inner), generate.verb(learning[-1].name))


def _just_refused(state, speaker: str, name: str) -> bool:
    """Whether the speaker's last goal asked for `name` and failed: the robot did not know it."""
    records = state.goals.records
    for record in sorted(records.values(), key=lambda r: r.goal_id, reverse=True):
        if record.by != speaker or record.announce == "now":
            continue
        term = record.goal
        return isinstance(term, Predicate) and term.name == name and record.status == "failed"
    return False


def _action_lesson_open(state) -> bool:
    return bool(state.goals.learning)


def asked_nothing(state) -> str:
    """A bare 'Yes.' or 'No.' when the robot asked nothing: while a lesson is open, what it is
    learning and how to go on or close it (the lesson stays open); else that it asked nothing."""
    learning = state.goals.learning
    if not learning:
        return generate.nothing_asked()
    return lesson_words.lesson_in_progress(generate.verb(learning[-1].name), len(learning[-1].steps))
