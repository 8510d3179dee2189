"""`langmap render`: PNGs of worlds, map distributions (Figs 7.6/7.7) and paths."""

import json

import matplotlib.image as mpimg
import numpy as np

from bridge.cli import main
from bridge.config import config_path
from bridge.messages import MapDistribution, MapNode, Particle, RobotEstimate
from bridge.sim import geometry as geo
from bridge.sim.worlds import hydrant_cone, office_kitchen
from bridge.sim.render import picture
from bridge.sim.world import dump_world


def hypotheses(world, n=10):
    """Hydrants hypothesized behind the observed cone, in the map frame (the start pose)."""
    cone = next(o for o in world.objects if o.label == "cone")
    cx, cy = geo.to_frame(world.robot, cone.x, cone.y)
    seen = MapNode(id="c", kind="object", label="cone", status="observed", mean=(cx, cy), cov=((0.1, 0), (0, 0.1)))
    particles = [Particle(weight=1 / n, nodes=[seen, MapNode(id="h", kind="object", label="hydrant",
                                                              status="hypothesized", mean=(cx + 1.5, cy + 0.2 * k - 1),
                                                              cov=((0.3, 0), (0, 0.3)))]) for k in range(n)]
    return MapDistribution(seq=1, observation_seq=0, stamp=0.0, ess=float(n),
                           robot=RobotEstimate(x=0.0, y=0.0, theta=0.0), particles=particles)


def test_render_writes_a_png_of_the_requested_size(tmp_path, capsys):
    world = hydrant_cone.generate("2H1C", seed=3, sensor_range=3, relation="behind")
    wpath = tmp_path / "w.yaml"
    dump_world(world.raw, wpath)
    out = tmp_path / "w.png"
    assert main(["render", "--world", str(wpath), "-o", str(out), "--size", "640x480"]) == 0
    image = mpimg.imread(out)
    assert image.shape[:2] == (480, 640)
    assert image[..., :3].std() > 0.05  # something is drawn, not a blank canvas
    assert "wrote" in capsys.readouterr().out


def test_distribution_and_path_are_drawn(tmp_path):
    world = hydrant_cone.generate("1H1C", seed=1, relation="behind")
    plain, drawn = tmp_path / "plain.png", tmp_path / "drawn.png"
    picture(world, plain)
    dist_path, traj_path = tmp_path / "d.json", tmp_path / "t.json"
    dist_path.write_text(hypotheses(world).to_json())
    traj_path.write_text(json.dumps({"points": [[0.5, 0, 0], [1.5, 0, 0], [2.5, 1, 0.7]], "sdc_breaks": [1]}))
    wpath = tmp_path / "w.yaml"
    dump_world(world.raw, wpath)
    assert main(["render", "--world", str(wpath), "--distribution", str(dist_path), "--trajectory", str(traj_path),
                 "-o", str(drawn)]) == 0
    a, b = mpimg.imread(plain), mpimg.imread(drawn)
    assert a.shape == b.shape == (800, 800, 4)
    assert np.abs(a - b).sum() > 100  # the hypotheses and the path changed the picture


def test_region_world_and_distribution_alone(tmp_path):
    picture(office_kitchen.generate(seed=2), tmp_path / "k.png", size=(500, 400))
    assert mpimg.imread(tmp_path / "k.png").shape[:2] == (400, 500)
    picture(None, tmp_path / "d.png", distribution=hypotheses(hydrant_cone.generate("1H1C", seed=0)))
    assert (tmp_path / "d.png").stat().st_size > 1000


def test_render_refuses_bad_input(tmp_path, capsys):
    bad = tmp_path / "d.json"
    bad.write_text('{"schema": "langmap.map/1", "seq": 0}')
    assert main(["render", "--distribution", str(bad), "-o", str(tmp_path / "x.png")]) == 2
    assert "observation_seq" in capsys.readouterr().err
    assert main(["render", "-o", str(tmp_path / "x.png")]) == 2
    assert main(["render", "--world", "missing.yaml", "-o", str(tmp_path / "x.png")]) == 2
    assert not (tmp_path / "x.png").exists()


def test_render_draws_a_corpus_demonstration(tmp_path):
    corpus = config_path("worlds", "office-floor", "office-floor-s1.corpus.yaml")
    out = tmp_path / "demo.png"
    assert main(["render", "--corpus", str(corpus), "--direction", "office-floor-s1-d2", "-o", str(out)]) == 0
    assert mpimg.imread(out).shape[:2] == (800, 800)
    assert main(["render", "--corpus", str(corpus), "--direction", "nope", "-o", str(tmp_path / "x.png")]) == 2


def test_render_live_takes_the_distribution_from_the_stream(tmp_path, make_peer, endpoint):
    import threading

    from bridge import keys

    world = hydrant_cone.generate("1H1C", seed=0)
    wpath = tmp_path / "w.yaml"
    dump_world(world.raw, wpath)
    mapper = make_peer("mapper")
    stop = threading.Event()

    def stream():
        while not stop.wait(0.1):
            mapper.put(keys.map_distribution(), hypotheses(world))

    feeder = threading.Thread(target=stream, daemon=True)
    feeder.start()
    try:
        out = tmp_path / "live.png"
        assert main(["render", "--world", str(wpath), "--live", "--timeout", "10", "-o", str(out),
                     "--connect", endpoint, "--listen", "tcp/127.0.0.1:0"]) == 0
        assert mpimg.imread(out).shape[:2] == (800, 800)
    finally:
        stop.set()
        feeder.join()
