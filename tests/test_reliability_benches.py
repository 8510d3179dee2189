"""The fleet and soak benches' own arithmetic: what a decision latency is, and what "flat" means."""

from policy.experiments.fleet import decision_latencies
from policy.experiments.soak import flatness


def test_a_decision_latency_runs_from_the_cue_that_allows_it_to_the_decision():
    cues = [(1.0, "language", "parsed"), (1.3, "policy", "decision"), (2.0, "robot-sim", "action_done"),
            (2.1, "mapper", "ready"), (2.5, "policy", "decision"), (3.0, "policy", "decision"),
            (4.0, "robot-sim", "action_done")]
    assert [round(x, 6) for x in decision_latencies(cues)] == [0.3, 0.5]   # a decision with no cue counts nothing


def test_flat_means_memory_within_ten_percent_and_no_more_files_or_threads():
    def window(rss, files, threads):
        return {"peers": {"policy": {"rss_mb": rss, "files": files, "threads": threads}}}
    assert flatness([window(100, 20, 10), window(109, 20, 10)])["policy"]["flat"]
    assert not flatness([window(100, 20, 10), window(111, 20, 10)])["policy"]["flat"]
    assert not flatness([window(100, 20, 10), window(100, 21, 10)])["policy"]["flat"]
    assert not flatness([window(100, 20, 10), window(100, 20, 11)])["policy"]["flat"]
