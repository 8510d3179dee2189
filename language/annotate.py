"""Annotation and behavior inference from extended SDCs (thesis §5.2).

Annotations are what a direction says exists: one entity per landmark mention (kind
`region` when its head word names a region) and, per clause, the navigation relation
between the landmark and its navigation landmark plus the clause's own relation with no
ground, which marks the landmark as that clause's goal. A path constraint's landmark that
the clause does not already name ("stay left of the building") is an entity with no
relation: it exists, and is no goal. An avoided one ("don't go into the kitchen") yields
nothing, so the mapper hypothesizes no place the robot might then head for
(docs/contracts.md, "What a clause carries"). Behaviors are, per SDC, the action (its verb)
and the constraints its relation and verb put on the path.
"""

from __future__ import annotations

from typing import Optional

from bridge.messages import SDC, Annotations, Behavior, Constraint, Entity, Relation

from .vocabulary import Vocabulary


def kind_of(label: str, vocab: Vocabulary) -> str:
    """`region` when the head word names a region ("conference room", "hallway"), else `object`."""
    return "region" if label.split()[-1] in vocab.region_words or label in vocab.region_words else "object"


def annotations(sdcs: list[SDC], command_id: str, vocab: Vocabulary) -> Annotations:
    """§5.2 annotation inference: the entities and relations the SDCs imply."""
    entities: list[Entity] = []
    relations: list[Relation] = []

    def entity(label: str) -> str:
        ref = f"e{len(entities)}"
        entities.append(Entity(ref=ref, label=label, kind=kind_of(label, vocab)))
        return ref

    for sdc in sdcs:
        if sdc.landmark is None:
            continue
        figure = entity(sdc.landmark)
        if sdc.nav_landmark is not None and sdc.nav_relation is not None:
            relations.append(Relation(relation=sdc.nav_relation, figure=figure, ground=entity(sdc.nav_landmark)))
        relations.append(Relation(relation=sdc.relation or vocab.default_relation, figure=figure, ground=None))
    for sdc in sdcs:
        named = {sdc.landmark, sdc.nav_landmark}
        for c in sdc.constraints:
            if not c.negated and c.landmark is not None and c.landmark not in named:
                entity(c.landmark)
                named.add(c.landmark)
    result = Annotations(command_id=command_id, entities=entities, relations=relations)
    result.validate()
    return result


def behavior(index: int, sdc: SDC, vocab: Vocabulary) -> Behavior:
    """§5.2 behavior inference for one SDC: its action and the constraints on the path."""
    constraints: list[Constraint] = []
    heading: Optional[str] = vocab.verb_headings.get(sdc.verb or "")
    if heading is not None:
        constraints.append(Constraint(kind="heading", relation=heading))
    if sdc.landmark is not None and sdc.relation is not None:
        kind = vocab.constraint_kinds.get(sdc.relation, "goal")
        constraints.append(Constraint(kind=kind, relation=sdc.relation, landmark=sdc.landmark))
    return Behavior(sdc_index=index, action=sdc.verb or "go", constraints=constraints)


def behaviors(sdcs: list[SDC], vocab: Vocabulary) -> list[Behavior]:
    return [behavior(i, sdc, vocab) for i, sdc in enumerate(sdcs)]
