steps:
  - {sentence: 1, action: fill, object: reservoir, modifiers: [water]}
  - {sentence: 2, action: switch on, object: machine}
  - {sentence: 2, action: wait, object: null, until: true}
  - {sentence: 3, action: put, object: coffee, location: {relation: into, object: holder}}
  - {sentence: 4, action: press down, object: coffee}
  - {sentence: 5, action: insert, object: holder, modifiers: [filter], location: {relation: into, object: head}}
  - {sentence: 6, action: turn, object: holder, modifiers: [filter], until: true}
  - {sentence: 7, action: place, object: cup, modifiers: [espresso], location: {relation: under, object: spouts}}
  - {sentence: 8, action: press, object: button, modifiers: [espresso], times: 1}
  - {sentence: 10, action: remove, object: holder, modifiers: [filter]}
  - {sentence: 10, action: knock out, object: grounds, modifiers: [coffee]}
constraints:
  - {sentence: 11, action: touch, object: head}
