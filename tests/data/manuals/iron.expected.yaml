steps:
  - {sentence: 1, action: unplug, object: iron}
  - {sentence: 2, action: open, object: cover, modifiers: [water, inlet]}
  - {sentence: 3, action: fill, object: tank, modifiers: [water]}
  - {sentence: 4, action: close, object: cover, modifiers: [water, inlet]}
  - {sentence: 5, action: stand, object: iron}
  - {sentence: 6, action: plug, object: iron, location: {relation: into, object: outlet}}
  - {sentence: 7, action: turn, object: dial, modifiers: [temperature]}
  - {sentence: 8, action: wait, object: null, until: true}
  - {sentence: 9, action: press, object: button, modifiers: [steam]}
  - {sentence: 11, action: refill, object: tank, condition: true}
constraints:
  - {sentence: 10, action: leave, object: iron}
