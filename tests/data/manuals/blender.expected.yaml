steps:
  - {sentence: 1, action: place, object: base, modifiers: [blender], location: {relation: "on", object: surface}}
  - {sentence: 2, action: put, object: ingredients, location: {relation: into, object: jar}}
  - {sentence: 3, action: fit, object: lid, location: {relation: "on", object: jar}}
  - {sentence: 3, action: press down, object: lid}
  - {sentence: 4, action: set, object: jar, location: {relation: "on", object: base}}
  - {sentence: 5, action: turn, object: dial, modifiers: [speed]}
  - {sentence: 6, action: press, object: button, modifiers: [PULSE], times: 3}
  - {sentence: 7, action: blend, object: null, until: true}
  - {sentence: 9, action: lift, object: jar}
  - {sentence: 10, action: pour, object: smoothie, location: {relation: into, object: glasses}}
constraints:
  - {sentence: 8, action: remove, object: jar}
