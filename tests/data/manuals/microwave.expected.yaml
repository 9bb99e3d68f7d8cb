steps:
  - {sentence: 1, action: open, object: door}
  - {sentence: 2, action: put, object: food, location: {relation: in, object: dish}}
  - {sentence: 3, action: place, object: dish, location: {relation: "on", object: turntable}}
  - {sentence: 4, action: close, object: door}
  - {sentence: 5, action: press, object: button, modifiers: [Power, Level], times: 2}
  - {sentence: 6, action: turn, object: knob, modifiers: [timer]}
  - {sentence: 7, action: press, object: button, modifiers: [START]}
  - {sentence: 8, action: open, object: door, condition: true}
  - {sentence: 9, action: remove, object: dish}
constraints:
  - {sentence: 10, action: operate, object: oven}
