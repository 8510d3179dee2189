"""language.wordnet and its reader: the open-time tables are cached, reused while the database is unchanged,
rebuilt when it changes, and give the same answers as nltk's own reader."""

import os
import shutil
import subprocess
import sys
import warnings

import nltk
import pytest
from nltk.corpus.reader.wordnet import WordNetCorpusReader

from language import stamped, wordnet as wordnet_mod, wordnet_reader

WORDS = ["door", "doors", "hydrant", "cone", "kitchen", "big", "better", "went", "sofa", "lab", "hallway"]


@pytest.fixture(scope="module")
def database(tmp_path_factory):
    """A private copy of the provisioned WordNet, so a test may change its files (nltk reads
    corpora only under its data path)."""
    live = wordnet_mod.wordnet()
    assert live is not None, "WordNet is not provisioned: run `make setup`"
    data = tmp_path_factory.mktemp("nltk_data")
    shutil.copytree(wordnet_mod.default_root(), data / "corpora" / "wordnet")
    nltk.data.path.insert(0, str(data))
    yield data / "corpora" / "wordnet"
    nltk.data.path.remove(str(data))


def answers(reader) -> list:
    return [([s.name() for s in reader.synsets(w)], reader.morphy(w), sorted(reader._lemma_pos_offset_map.get(w, {})))
            for w in WORDS] + [[s.name() for s in reader.synsets("big", "s")], len(reader._lemma_pos_offset_map)]


def test_a_second_open_reuses_the_tables_and_answers_as_nltk_does(database, tmp_path):
    tables = tmp_path / "tables.pickle"
    first = wordnet_reader.open_wordnet(database, tables)
    assert first is not None and first._tables is None            # built from the database text
    assert stamped.read_stamped(tables, wordnet_reader.stamp(database)) is not None
    second = wordnet_reader.open_wordnet(database, tables)
    assert second._tables is not None                             # read from the pickle
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)
        plain = WordNetCorpusReader(str(database), None)
    assert answers(second) == answers(first) == answers(plain)


def test_a_changed_database_file_rebuilds_the_tables(database, tmp_path):
    tables = tmp_path / "tables.pickle"
    assert wordnet_reader.open_wordnet(database, tables) is not None
    index = database / "index.noun"
    stat = index.stat()
    os.utime(index, ns=(stat.st_atime_ns, stat.st_mtime_ns + 10**9))
    assert stamped.read_stamped(tables, wordnet_reader.stamp(database)) is None
    reopened = wordnet_reader.open_wordnet(database, tables)
    assert reopened._tables is None                               # rebuilt, and cached again
    assert stamped.read_stamped(tables, wordnet_reader.stamp(database)) is not None


def test_a_corrupt_tables_file_is_rebuilt_not_trusted(database, tmp_path):
    tables = tmp_path / "tables.pickle"
    tables.write_bytes(b"not a pickle")
    reader = wordnet_reader.open_wordnet(database, tables)
    assert reader is not None and reader._tables is None
    assert "door.n.01" in [s.name() for s in reader.synsets("door")]


def test_nltk_is_imported_without_scipy_stats_and_leaves_it_importable():
    code = ("import sys; from language.wordnet import wordnet; door = wordnet().synsets('door')[0].name();"
            "print('scipy.stats' not in sys.modules, door);"
            "import scipy.stats; print(scipy.stats.norm.cdf(0.0))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True,
                         cwd=os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    assert out.stdout.split() == ["True", "door.n.01", "0.5"]


def test_importing_the_readers_of_wordnet_leaves_nltk_unimported_until_wordnet_is_opened():
    code = ("import sys; import language.wordnet, language.word_similarity, policy.words, policy.decision;"
            "print('nltk' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True,
                         cwd=os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    assert out.stdout.split() == ["False"]
