# Utterances said while a command runs, and what each is (language/utterance.py; docs/contracts.md,
# "Utterances that add to a command"). `running` is the command being followed and what the
# robot does in it (the landmark it goes for, the place its action targets). Per utterance:
# `kind` (command | addition | correction), and as it applies `control` (stop | back), `reject`
# (the label a correction rejects) and `relations` ("relation | figure label | ground label").
running: {command: "go to the hydrant", landmark: hydrant, place: g3_0}
utterances:
  - {text: "it's behind the cone", kind: addition, relations: ["behind | hydrant | cone"]}
  - {text: "it is next to the trash can", kind: addition, relations: ["next to | hydrant | trash can"]}
  - {text: "oh and it's near the door", kind: addition, relations: ["near | hydrant | door"]}
  - {text: "The kitchen is down the hall on the left.", kind: addition, relations: ["down | kitchen | hall"]}
  - {text: "the cone is behind the bench", kind: addition, relations: ["behind | cone | bench"]}
  - {text: "not that one", kind: correction, reject: hydrant}
  - {text: "No, not that one!", kind: correction, reject: hydrant}
  - {text: "not that hallway", kind: correction, reject: hallway}
  - {text: "nope, not that door", kind: correction, reject: door}
  - {text: "the other hydrant", kind: correction, reject: hydrant}
  - {text: "no, the other one", kind: correction, reject: hydrant}
  - {text: "that's the wrong hydrant", kind: correction, reject: hydrant}
  - {text: "you are going to the wrong one", kind: correction, reject: hydrant}
  - {text: "that is not it", kind: correction, reject: hydrant}
  - {text: "it isn't that one", kind: correction, reject: hydrant}
  - {text: "wrong way", kind: correction, reject: hydrant}
  - {text: "no", kind: correction, reject: hydrant}
  - {text: "go back", kind: correction, control: back}
  - {text: "Go back the way you came.", kind: correction, control: back}
  - {text: "stop", kind: correction, control: stop}
  - {text: "Stop!", kind: correction, control: stop}
  - {text: "wait", kind: correction, control: stop}
  - {text: "stop right there", kind: correction, control: stop}
  # commands: they start over, whatever words they share with the ones above
  - {text: "go to the kitchen", kind: command}
  - {text: "do not go into the kitchen", kind: command}
  - {text: "stop at the door", kind: command}
  - {text: "go back to the lobby", kind: command}
  - {text: "take the other door on the left", kind: command}
  - {text: "turn around and go past the cone", kind: command}
