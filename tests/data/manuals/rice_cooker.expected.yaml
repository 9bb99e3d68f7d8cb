steps:
  - {sentence: 1, action: measure, object: rice}
  - {sentence: 2, action: rinse, object: rice}
  - {sentence: 3, action: put, object: rice, location: {relation: into, object: pot}}
  - {sentence: 4, action: add, object: water}
  - {sentence: 5, action: wipe, object: outside}
  - {sentence: 6, action: place, object: pot, location: {relation: in, object: cooker}}
  - {sentence: 7, action: close, object: lid, until: true}
  - {sentence: 8, action: press, object: key, modifiers: [Cook]}
  - {sentence: 10, action: open, object: lid}
  - {sentence: 10, action: stir, object: rice}
constraints: []
