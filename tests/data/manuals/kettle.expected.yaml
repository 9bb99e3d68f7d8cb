steps:
  - {sentence: 1, action: open, object: lid}
  - {sentence: 2, action: fill, object: kettle}
  - {sentence: 3, action: close, object: lid}
  - {sentence: 4, action: place, object: kettle, location: {relation: "on", object: base}}
  - {sentence: 5, action: plug, object: base, location: {relation: into, object: socket}}
  - {sentence: 6, action: press, object: switch, modifiers: [power], times: 1}
  - {sentence: 8, action: lift, object: kettle}
  - {sentence: 9, action: pour, object: water, location: {relation: into, object: cup}}
constraints:
  - {sentence: 10, action: open, object: lid}
