# The method's Text 1 (Hung & Yoshimi), water thermos pot.
steps:
  - {sentence: 1, action: press, object: key, modifiers: [Lock/Unlock], times: 1}
  - {sentence: 2, action: place, object: cup, location: {relation: beneath, object: spout}}
  - {sentence: 2, action: press, object: key, modifiers: [Push]}
constraints: []
