steps:
  - {sentence: 1, action: open, object: door, modifiers: [refrigerator]}
  - {sentence: 2, action: fill, object: tank, modifiers: [water]}
  - {sentence: 3, action: insert, object: tank, modifiers: [water], location: {relation: into, object: bin}}
  - {sentence: 4, action: close, object: door, modifiers: [refrigerator]}
  - {sentence: 5, action: press, object: button, modifiers: [Water]}
  - {sentence: 6, action: hold, object: glass, location: {relation: under, object: outlet}}
  - {sentence: 7, action: push, object: lever, modifiers: [dispenser], until: true}
  - {sentence: 9, action: press, object: button, modifiers: [LOCK]}
  - {sentence: 10, action: clean, object: tray, modifiers: [drip]}
constraints:
  - {sentence: 8, action: use, object: dispenser}
