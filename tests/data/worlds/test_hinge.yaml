# Primitive test: the microwave's door (open / close), timer knob (turn) and keys; a mode of a
# fixed time for the monitors' test ("Do not open the door during cooking").
directives:
- add_model:
    name: counter
    file: package://manualplan/counter.sdf
- add_weld:
    parent: world
    child: counter::counter
    X_PC: {translation: [0.75, 0.0, 0.78]}
- add_model:
    name: microwave
    file: package://manualplan/microwave.sdf
- add_weld:
    parent: counter::top_surface
    child: microwave::body
    X_PC: {translation: [0.15, 0.05, 0.0]}

manualplan:
  robot:
    base: [0.0, 0.0, 0.0]
    joints: {torso_lift_joint: 0.2}
  modes:
    cooking:
      starts: start button
      stops: [door]
      lasts: 60
  elements:
  - name: door
    aliases: [microwave door, oven door]
    kind: hinge
    model: microwave
    body: door
    hinge:
      joint: door_hinge
      open_threshold: 1.0
      closed_threshold: 0.05
      handle: {frame: door_handle_grasp, approach: [1, 0, 0]}
      push: {point: door_push_point, direction: [1, 0, 0]}
  - name: timer knob
    aliases: [knob, timer, dial, timer dial]
    kind: knob
    model: microwave
    body: timer_knob
    knob:
      joint: timer_knob_joint
      handle: {frame: knob_grasp, approach: [1, 0, 0]}
  - name: start button
    aliases: [start key, start/enter button]
    kind: button
    model: microwave
    body: start_button
    press: {joint: start_button_joint, point: start_button_press_point,
            direction: [1, 0, 0], threshold: 0.004, travel: 0.006}
