appliance: steam cleaner
style: card
steps:
  - {line: 3, action: unscrew, object: cap, categories: [layout, telegraphic]}
  - {line: 3, action: fill, object: tank, categories: [layout, telegraphic]}
  - {line: 3, action: refit, object: cap, categories: [layout, telegraphic]}
  - {line: 6, action: plug in, object: cleaner, categories: [layout, coordination]}
  - {line: 6, action: switch on, object: cleaner, categories: [layout, pronoun, coordination]}
  - {line: 7, action: wait, object: null, categories: [layout, telegraphic]}
  - {line: 9, action: hold, object: nozzle, categories: [layout, telegraphic]}
  - {line: 9, action: press, object: trigger, categories: [layout, telegraphic]}
  - {line: 13, action: switch off, object: null, categories: [layout, telegraphic]}
  - {line: 13, action: unplug, object: null, categories: [layout, telegraphic]}
  - {line: 13, action: let, object: null, categories: [layout, telegraphic, non-imperative]}
  - {line: 14, action: empty, object: tank, categories: [layout]}
  - {line: 14, action: let, object: tank, categories: [layout, pronoun, non-imperative]}
constraints:
  - {line: 4, action: add, object: detergents, categories: [layout, telegraphic, negation, coordination]}
  - {line: 4, action: add, object: descaler, categories: [layout, telegraphic, negation, coordination]}
  - {line: 10, action: point, object: nozzle, location: {relation: at, object: people}, categories: [layout, negation, coordination]}
  - {line: 10, action: point, object: nozzle, location: {relation: at, object: pets}, categories: [layout, negation, coordination]}
  - {line: 10, action: point, object: nozzle, location: {relation: at, object: plants}, categories: [layout, negation, coordination]}
  - {line: 11, action: let, object: cord, categories: [layout, negation]}
  - {line: 15, action: store, object: cleaner, categories: [layout, negation]}
  - {line: 17, action: allow, object: children, mood: passive, categories: [negation, non-imperative]}
  - {line: 18, action: touch, object: nozzle, categories: [layout, negation]}
checks: []
nothing:
  - {line: 1, why: heading}
  - {line: 2, why: heading, categories: [layout]}
  - {line: 5, why: heading, categories: [layout]}
  - {line: 8, why: heading, categories: [layout]}
  - {line: 12, why: heading, categories: [layout]}
  - {line: 16, why: caution, categories: [statement, layout]}
