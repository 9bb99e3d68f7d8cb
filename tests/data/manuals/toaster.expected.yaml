steps:
  - {sentence: 1, action: plug in, object: toaster}
  - {sentence: 2, action: insert, object: slices, location: {relation: into, object: slots}}
  - {sentence: 3, action: turn, object: dial, modifiers: [browning, control]}
  - {sentence: 4, action: push down, object: lever, until: true}
  - {sentence: 6, action: press, object: button, modifiers: [CANCEL]}
  - {sentence: 7, action: lift, object: lever}
  - {sentence: 9, action: unplug, object: toaster}
  - {sentence: 10, action: slide out, object: tray, modifiers: [crumb]}
  - {sentence: 10, action: empty, object: tray}
constraints:
  - {sentence: 8, action: insert, object: utensils}
