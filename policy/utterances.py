"""What a later utterance changes for the policy (thesis §9.3): the command goes on, its history kept.

An addition or a correction reaches the mapper as annotations (the belief changes there);
here it may add to the clause being followed ("the kitchen is down the hall": the clause
going to the kitchen now has its navigation landmark), stop the robot at once, or send it
back to where it last decided.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Optional, Sequence

from bridge.messages import SDC, Action, MapDistribution, Parse

from .actions import PlaceGraph


def amended(sdcs: Sequence[SDC], sdc_index: int, addition: Parse) -> list[SDC]:
    """The command's clauses with what an addition says of the landmark of clause `sdc_index`
    and later ones: a navigation relation and landmark, a side, where the clause had none."""
    out = list(sdcs)
    for said in addition.sdcs:
        for i in range(sdc_index, len(out)):
            sdc = out[i]
            if sdc.landmark is None or said.landmark != sdc.landmark:
                continue
            changes = {}
            if sdc.nav_landmark is None and said.nav_landmark is not None:
                changes.update(nav_relation=said.nav_relation, nav_landmark=said.nav_landmark)
            if sdc.side is None and said.side is not None:
                changes["side"] = said.side
            out[i] = replace(sdc, **changes)
            break
    return out


def halt(command_id: str, sdc_index: int) -> Action:
    """"stop": the robot stays where it is, now."""
    return Action(command_id=command_id, sdc_index=sdc_index, kind="stop")


def back(command_id: str, sdc_index: int, distribution: MapDistribution, visited: Sequence[str]) -> Optional[Action]:
    """"go back": a backtrack to the last place the robot decided at before this one, along the
    place graph; None when it has been nowhere else in this command (or cannot get there)."""
    here = distribution.places.visited
    target = next((p for p in reversed(visited) if p != here), None)
    if here is None or target is None:
        return None
    graph = PlaceGraph(distribution.places)
    if target not in graph.index or here not in graph.index:
        return None
    path = graph.path(here, target)
    if path is None:
        return None
    return Action(command_id=command_id, sdc_index=sdc_index, kind="backtrack", target=target, path=path)
