"""language.wordnet_memo: WordNet's answers kept across processes, so a process that asks only
what was asked before never opens WordNet, and gets the same answers."""

import os
import subprocess
import sys

from language import wordnet as wordnet_state
from language import wordnet_memo
from language.wordnet_memo import Memo, remembered

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ASK = ("import sys; from pathlib import Path; import language.wordnet_memo as memo; "
       "memo.MEMO_FILE = Path({path!r}); "
       "from language import similarity, wordnet; from policy.words import root_forms; "
       "print(similarity('sofa', 'couch'), sorted(root_forms('tiled')), wordnet.is_open(), 'nltk' in sys.modules)")


def ask(path) -> list[str]:
    out = subprocess.run([sys.executable, "-c", ASK.format(path=str(path))], capture_output=True, text=True,
                         check=True, cwd=ROOT)
    return out.stdout.strip().rsplit(" ", 2)


def test_a_second_process_gets_the_same_answers_without_opening_wordnet(tmp_path):
    memo = tmp_path / "memo.pickle"
    first, opened, nltk_loaded = ask(memo)
    assert (opened, nltk_loaded) == ("True", "True") and memo.is_file()
    second, opened, nltk_loaded = ask(memo)
    assert second == first and (opened, nltk_loaded) == ("False", "False")


def test_a_memo_of_another_database_is_not_read(tmp_path):
    path = tmp_path / "memo.pickle"
    old = Memo(path, {"files": [("data.noun", 1, 1)]})
    old.put(("f", ("a",)), 1.0)
    old.save()
    assert Memo(path, {"files": [("data.noun", 1, 1)]}).get(("f", ("a",))) == 1.0
    assert Memo(path, {"files": [("data.noun", 2, 1)]}).answers == {}


def test_processes_saving_at_once_keep_each_others_answers(tmp_path):
    path, stamp = tmp_path / "memo.pickle", {"files": []}
    a, b = Memo(path, stamp), Memo(path, stamp)
    a.put(("f", (1,)), "one")
    b.put(("f", (2,)), "two")
    a.save()
    b.save()
    assert Memo(path, stamp).answers == {("f", (1,)): "one", ("f", (2,)): "two"}


def test_only_answers_given_while_wordnet_is_open_are_kept(tmp_path, monkeypatch):
    memo = Memo(tmp_path / "memo.pickle", {"files": []})
    monkeypatch.setattr(wordnet_memo, "shared", lambda: memo)
    calls = []

    @remembered()
    def double(x):
        calls.append(x)
        return 2 * x

    monkeypatch.setattr(wordnet_state, "is_open", lambda: False)
    assert double(2) == 4 and double(2) == 4 and calls == [2, 2] and memo.new == {}
    monkeypatch.setattr(wordnet_state, "is_open", lambda: True)
    assert double(3) == 6 and double(3) == 6 and calls == [2, 2, 3]
    assert list(memo.new.values()) == [6]
