steps:
  - {sentence: 1, action: unplug, object: cord, modifiers: [power]}
  - {sentence: 2, action: press, object: button, modifiers: [lid, release]}
  - {sentence: 2, action: open, object: lid}
  - {sentence: 3, action: pour, object: water}
  - {sentence: 4, action: fill, object: pot}
  - {sentence: 5, action: close, object: lid, until: true}
  - {sentence: 6, action: plug, object: cord, modifiers: [power], location: {relation: into, object: outlet}}
  - {sentence: 7, action: press, object: key, modifiers: [Reboil], times: 1}
  - {sentence: 8, action: press, object: key, modifiers: [Lock/Unlock], condition: true}
  - {sentence: 9, action: hold, object: cup, location: {relation: under, object: spout}}
  - {sentence: 9, action: press, object: button, modifiers: [dispense]}
constraints:
  - {sentence: 10, action: move, object: pot}
