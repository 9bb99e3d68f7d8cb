appliance: deep fryer
style: pdf
steps:
  - {line: 6, action: keep, object: appliance, location: {relation: away from, object: curtains}, categories: [layout, attachment]}
  - {line: 16, action: remove, object: packaging, categories: [layout, coordination]}
  - {line: 16, action: remove, object: stickers, categories: [layout, coordination]}
  - {line: 17, action: wash, object: basket, location: {relation: in, object: water}, categories: [layout, coordination]}
  - {line: 17, action: wash, object: lid, location: {relation: in, object: water}, categories: [layout, coordination]}
  - {line: 17, action: dry, object: basket, categories: [layout, pronoun, coordination]}
  - {line: 17, action: dry, object: lid, categories: [layout, pronoun, coordination]}
  - {line: 20, action: insert, object: plug, location: {relation: into, object: socket}, categories: [layout, coordination]}
  - {line: 20, action: set, object: thermostat, categories: [layout, coordination]}
  - {line: 21, action: wait, object: null, categories: [layout]}
  - {line: 22, action: lower, object: basket, location: {relation: into, object: oil}, categories: [layout, coordination]}
  - {line: 22, action: close, object: lid, categories: [layout, coordination]}
  - {line: 24, action: let, object: oil, categories: [non-imperative, coordination]}
  - {line: 24, action: discard, object: oil, categories: [pronoun, coordination]}
  - {line: 25, action: allow, object: null, categories: [non-imperative]}
  - {line: 27, action: wipe, object: unit, modifiers: [control], categories: [negation, modifiers]}
constraints:
  - {line: 3, action: immerse, object: unit, modifiers: [control], location: {relation: in, object: water}, label: WARNING, categories: [layout, negation, coordination, modifiers]}
  - {line: 3, action: immerse, object: cord, location: {relation: in, object: water}, label: WARNING, categories: [layout, negation, coordination]}
  - {line: 3, action: immerse, object: plug, location: {relation: in, object: water}, label: WARNING, categories: [layout, negation, coordination]}
  - {line: 4, action: leave, object: fryer, categories: [layout, negation]}
  - {line: 5, action: move, object: fryer, categories: [layout, negation]}
  - {line: 7, action: allow, object: children, categories: [layout, negation]}
  - {line: 8, action: use, object: fryer, categories: [layout, negation, statement]}
  - {line: 9, action: smoke, object: null, categories: [layout, negation, telegraphic]}
  - {line: 12, action: fill, object: basket, label: CAUTION, categories: [layout, negation, statement]}
  - {line: 13, action: drop, object: food, location: {relation: into, object: oil}, label: CAUTION, categories: [layout, negation]}
  - {line: 26, action: immerse, object: bowl, mood: passive, location: {relation: in, object: water}, categories: [negation, non-imperative]}
  - {line: 27, action: use, object: cleaners, modifiers: [abrasive], categories: [negation, modifiers]}
checks: []
nothing:
  - {line: 1, why: heading}
  - {line: 2, why: heading, categories: [layout]}
  - {line: 10, why: description, categories: [statement]}
  - {line: 11, why: other, categories: [layout]}   # CAUTION box title
  - {line: 14, why: other, categories: [layout]}   # page number and running header
  - {line: 15, why: heading, categories: [layout]}
  - {line: 18, why: other, categories: [layout]}   # continuation of line 17
  - {line: 19, why: heading, categories: [layout]}
  - {line: 23, why: heading, categories: [layout]}
