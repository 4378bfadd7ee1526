"""Template grammar that writes ALFRED-style language for an expert episode.

ALFRED's crowd workers wrote, for every expert demonstration, a goal ("Put a washed apple in
the fridge.") and one step instruction per sub-goal ("Turn around and walk to the sink.",
"Rinse the apple in the sink."). This package writes the same two kinds of text from what the
expert did, so that instructions carry the information a learner needs:

- navigation instructions are read off the executed path (turns, steps forward, a step to the
  side, looking up or down) and end at the destination, named with a synonym and optionally a
  colour or a relation to nearby furniture ("the counter to the left of the fridge");
- objects are named with ALFRED-like synonyms ("fridge" / "refrigerator"), a colour taken from
  the entity's rgb and where they are ("the apple on the counter"); the text follows the
  episode (a sliced apple becomes "a slice of apple", a bowl that got an apple becomes "the
  bowl with the apple in it").

Every sentence comes from a template with a stable id (``goal.pick_heat.3``, ``PutObject.2``,
``nav.walk.1``). A fixed quarter of them, at least one per sub-goal kind, navigation path shape
and task type, forms the held-out split, so an evaluation can ask how a model copes with
phrasings it never saw. All text is built from the tables of this package, which is how
``all_words`` can list every word the grammar produces (the vocabulary is built from it).

Modules, each importing only those above it:

- ``nouns``: synonyms per catalog category, plurals, articles, names of slices;
- ``colours``: the nearest colour name of an rgb;
- ``relations``: prepositions (in / on, into / onto, from / off) and furniture relations;
- ``templates``: goal and step templates, state adjectives, navigation registers and
  summaries (the paraphrase tables, with their held-out flags);
- ``splits``: template ids and the train / held-out split;
- ``words``: the tokenizer (``normalize``) and ``all_words``, every token the grammar writes;
- ``state``: what the text knows of the episode so far, and how a sub-goal changes it;
- ``phrases``: the writer's choices and noun phrases;
- ``navigation``: path-derived navigation instructions (``path_legs`` and their wording);
- ``annotation``: ``annotate`` an episode into ``Annotation``s (goal and interaction text).

Import direction: ``lacma_mjx.data.vocab`` imports ``words`` (the tokenizer and the word
list) from here; nothing in this package imports ``lacma_mjx.data.vocab``.
"""

from lacma_mjx.tasks.language.annotation import Annotation, annotate
from lacma_mjx.tasks.language.colours import COLOURS, colour_name
from lacma_mjx.tasks.language.navigation import path_legs
from lacma_mjx.tasks.language.nouns import (CORNER, EGG_SLICED, EGG_VERBS, FLOOR, NOUNS,
                                            SLICE_BASES, SLICE_FORMS, SLICE_VERBS, synonyms)
from lacma_mjx.tasks.language.relations import (PREP_AT, PREP_FROM, PREP_TO, REL_CONTAINS,
                                                REL_CONTAINS_ON, REL_LEFT, REL_NEAR, REL_ON,
                                                REL_RIGHT, REL_UNDER)
from lacma_mjx.tasks.language.splits import SPLITS, template_ids
from lacma_mjx.tasks.language.templates import (GOAL_NAMES, GOAL_TEMPLATES, NAV_BRIEF, NAV_DIRS,
                                                NAV_HERE, NAV_HERE_PITCH, NAV_TURN, NAV_WALK,
                                                PITCH_DIRS, PITCH_PREFIX, STATE_ADJECTIVES,
                                                STEP_TEMPLATES)
from lacma_mjx.tasks.language.words import PUNCT, all_words, normalize, normalize_words

# Private helpers the tests use as language._Writer, ._plural and ._parse_noun (not API, so
# not in __all__; "x as x" marks a deliberate re-export).
from lacma_mjx.tasks.language.annotation import _Writer as _Writer
from lacma_mjx.tasks.language.nouns import _parse_noun as _parse_noun
from lacma_mjx.tasks.language.nouns import _plural as _plural

__all__ = [
    "Annotation", "annotate", "COLOURS", "colour_name", "path_legs", "CORNER", "EGG_SLICED",
    "EGG_VERBS", "FLOOR", "NOUNS", "SLICE_BASES", "SLICE_FORMS", "SLICE_VERBS", "synonyms",
    "PREP_AT", "PREP_FROM", "PREP_TO", "REL_CONTAINS", "REL_CONTAINS_ON", "REL_LEFT",
    "REL_NEAR", "REL_ON", "REL_RIGHT", "REL_UNDER", "SPLITS", "template_ids", "GOAL_NAMES",
    "GOAL_TEMPLATES", "NAV_BRIEF", "NAV_DIRS", "NAV_HERE", "NAV_HERE_PITCH", "NAV_TURN",
    "NAV_WALK", "PITCH_DIRS", "PITCH_PREFIX", "STATE_ADJECTIVES", "STEP_TEMPLATES", "PUNCT",
    "all_words", "normalize", "normalize_words",
]
