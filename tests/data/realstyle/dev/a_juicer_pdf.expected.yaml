appliance: juicer
style: pdf
steps:
  - {line: 4, action: handle, object: basket, modifiers: [filter], label: WARNING, categories: [modifiers, layout]}
  - {line: 5, action: switch off, object: juicer, location: {relation: at, object: dial}, categories: [layout, attachment]}
  - {line: 5, action: pull, object: plug, location: {relation: out of, object: socket}, categories: [layout, coordination]}
  - {line: 6, action: wait, object: null, categories: [non-imperative]}
  - {line: 7, action: take, object: pusher, location: {relation: out of, object: tube}, categories: [layout, attachment]}
  - {line: 8, action: pull, object: clips, modifiers: [locking], categories: [layout, purpose, modifiers, attachment]}
  - {line: 8, action: lift up, object: cover, location: {relation: "off", object: bowl}, categories: [coordination, attachment, layout]}
  - {line: 10, action: lift out, object: basket, modifiers: [filter], categories: [fronted, attachment, layout, modifiers]}
  - {line: 10, action: turn, object: basket, categories: [pronoun, fronted, layout]}
  - {line: 12, action: lift off, object: bowl, modifiers: [juice], categories: [layout, attachment, modifiers]}
  - {line: 12, action: empty, object: container, modifiers: [pulp], location: {relation: into, object: bin}, categories: [modifiers, layout]}
  - {line: 14, action: brush, object: mesh, location: {relation: under, object: water}, categories: [layout]}
  - {line: 15, action: hold, object: basket, location: {relation: up to, object: light}, categories: [attachment, purpose, layout]}
  - {line: 17, action: wash, object: parts, modifiers: [removable], location: {relation: in, object: water}, categories: [layout, modifiers]}
  - {line: 17, action: rinse, object: parts, categories: [pronoun]}
  - {line: 17, action: leave, object: parts, location: {relation: "on", object: rack}, categories: [pronoun, non-imperative, layout]}
  - {line: 19, action: wipe, object: unit, categories: [pronoun, layout]}
  - {line: 24, action: line, object: container, modifiers: [pulp], label: TIP, categories: [purpose, modifiers, layout]}
constraints:
  - {line: 19, action: hold, object: unit, modifiers: [motor], location: {relation: under, object: tap}, categories: [negation, coordination, modifiers]}
  - {line: 19, action: put, object: unit, location: {relation: in, object: dishwasher}, categories: [negation, coordination, pronoun]}
  - {line: 21, action: use, object: pads, modifiers: [scouring], categories: [negation, coordination, modifiers]}
  - {line: 21, action: use, object: bleach, categories: [negation, coordination]}
  - {line: 21, action: use, object: solvents, categories: [negation, coordination]}
checks: []
nothing:
  - {line: 1, why: other, categories: [layout]}
  - {line: 2, why: heading}
  - {line: 3, why: caution, categories: [statement, layout]}
  - {line: 9, why: other}
  - {line: 11, why: other}
  - {line: 13, why: other}
  - {line: 16, why: purpose, categories: [purpose]}
  - {line: 18, why: other}
  - {line: 20, why: other}
  - {line: 22, why: other}
  - {line: 23, why: description, categories: [statement, layout]}
  - {line: 25, why: other, categories: [layout]}
