# The method's Text 2 (Hung & Yoshimi), coffee maker. The method's own run got 6 of 10 right.
steps:
  - {sentence: 1, action: place, object: brewer, location: {relation: "on", object: surface}}
  - {sentence: 1, action: remove, object: sheet}
  - {sentence: 1, action: plug, object: null, location: {relation: into, object: outlet}}
  - {sentence: 3, action: lift, object: facing}
  - {sentence: 4, action: place, object: k-cup, location: {relation: into, object: housing}}
  - {sentence: 5, action: lower, object: facing}
  - {sentence: 6, action: depress, object: button}
  - {sentence: 7, action: fill, object: tank, modifiers: [Hot, Water]}
  - {sentence: 8, action: close, object: cover}
  - {sentence: 9, action: place, object: cup, modifiers: [coffee], location: {relation: in, object: area}}
  - {sentence: 10, action: press, object: button, modifiers: [BREWNOW]}
constraints:
  - {sentence: 2, action: remove, object: lid}
  - {sentence: 2, action: puncture, object: lid}
