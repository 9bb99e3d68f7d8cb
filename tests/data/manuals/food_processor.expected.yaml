steps:
  - {sentence: 1, action: place, object: unit, modifiers: [motor], location: {relation: "on", object: worktop}}
  - {sentence: 2, action: fit, object: bowl, location: {relation: onto, object: unit}}
  - {sentence: 2, action: turn, object: bowl}
  - {sentence: 3, action: put, object: blade, modifiers: [chopping], location: {relation: "on", object: shaft}}
  - {sentence: 4, action: add, object: vegetables, location: {relation: to, object: bowl}}
  - {sentence: 5, action: put, object: lid, location: {relation: "on", object: bowl}}
  - {sentence: 5, action: lock, object: lid}
  - {sentence: 6, action: plug in, object: processor, modifiers: [food]}
  - {sentence: 7, action: press, object: button, modifiers: [pulse], times: 2}
  - {sentence: 8, action: turn, object: control, modifiers: [speed]}
  - {sentence: 10, action: switch off, object: processor, modifiers: [food]}
  - {sentence: 10, action: unplug, object: processor}
  - {sentence: 11, action: remove, object: lid}
  - {sentence: 11, action: lift out, object: blade}
constraints:
  - {sentence: 9, action: touch, object: blade}
