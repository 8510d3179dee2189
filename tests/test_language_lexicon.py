"""language.lexicon: the parser's WordNet answers as nltk's reader does, without importing nltk,
and is rebuilt when the database changes."""

import os
import subprocess
import sys

from language import lexicon as lexicon_mod
from language import stamped
from language.gold import GOLD_DIR, UTTERANCES, load_gold, load_utterances
from language.wordnet import wordnet

IRREGULAR = ["geese", "men", "women", "mice", "went", "better", "stairs", "couches", "boxes", "knives",
             "ran", "walking", "tried", "biggest", "halls", "flurbometer", "teh", "trun", "Door", ""]


def words_of_every_gold_direction() -> set[str]:
    words = set(IRREGULAR)
    texts = [case.text for path in sorted(GOLD_DIR.glob("*.yaml")) if path.name != UTTERANCES
             for case in load_gold(path)]
    texts += [case.text for case in load_utterances()[1]]
    for text in texts:
        words.update(w.strip(".,;:!?\"'()").lower() for w in text.split())
    return words


def test_morphy_and_known_answer_as_nltk_does_on_every_gold_word():
    reader, lex = wordnet(), lexicon_mod.lexicon()
    assert reader is not None and lex is not None, "WordNet is not provisioned: run `make setup`"
    words = sorted(words_of_every_gold_direction())
    assert len(words) > 300
    for word in words:
        for pos in lexicon_mod.POS:
            assert lex.morphy(word, pos) == reader._morphy(word, pos), (word, pos)
        assert lex.known(word) == bool(reader.synsets(word)), word
        assert lex.known(word, "n") == bool(reader.synsets(word, "n")), word


def test_reading_a_direction_does_not_import_nltk():
    code = ("import sys; from language import read; p = read('go to the second doors on your left', 'c');"
            "print(p.sdcs[0].landmark, 'nltk' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True,
                         cwd=os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    assert out.stdout.split() == ["door", "False"]


def test_a_changed_database_file_rebuilds_the_lexicon(tmp_path):
    live = lexicon_mod.lexicon()
    root = lexicon_mod.provision() / "corpora" / "wordnet"
    saved = tmp_path / "lexicon.pickle"
    stamped.write_stamped(saved, lexicon_mod.stamp(root), live)
    assert lexicon_mod.open_lexicon(root, saved).lemmas == live.lemmas       # read back whole
    stale = {**lexicon_mod.stamp(root), "files": []}
    stamped.write_stamped(saved, stale, lexicon_mod.Lexicon({p: frozenset() for p in "nvar"}, {}))
    rebuilt = lexicon_mod.open_lexicon(root, saved)
    assert rebuilt.known("door") and rebuilt.lemmas == live.lemmas
    assert stamped.read_stamped(saved, lexicon_mod.stamp(root)) is not None  # and cached again
