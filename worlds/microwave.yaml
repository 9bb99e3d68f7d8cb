# A microwave oven on a counter (door, timer knob, start and stop keys), a cup beside it.
# The PR2 is added by the scene; it starts at `manualplan.robot.base`, facing +x.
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
- add_model:
    name: cup
    file: package://manualplan/cup.sdf
    default_free_body_pose: {cup: {translation: [0.6, -0.45, 0.78]}}

manualplan:
  robot:
    base: [0.0, 0.0, 0.0]
    joints: {torso_lift_joint: 0.2}
  modes:
    cooking:                          # "Do not open the door during cooking"
      aliases: [in operation, operating, running, heating, in use]
      starts: start button            # with the door closed,
      stops: [stop button, door]      # until the stop button or the door opens it,
      lasts: timer knob               # or the time the timer knob was set to runs out
  regions:
    microwave_cavity:
      frame: microwave::cavity_floor
      size: [0.2, 0.2, 0.03]
    counter_top:
      frame: counter::top_surface
      size: [0.56, 1.36, 0.03]
  elements:
  - name: microwave oven
    aliases: [microwave, oven]
    kind: fixed
    model: microwave
    body: body
    places: {in: microwave_cavity}
  - name: door
    aliases: [microwave door, oven door]
    kind: hinge
    model: microwave
    body: door
    hinge:
      joint: door_hinge
      open_threshold: 1.3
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
      settings:                       # a mechanical timer: 0–30 minutes over 4.5 rad
        scale: {unit: minute, from: [0, 0.0], to: [30, 4.5]}
        "off": 0.0
  - name: start button
    aliases: [start key, start/enter button, start pad]
    kind: button
    model: microwave
    body: start_button
    press: {joint: start_button_joint, point: start_button_press_point,
            direction: [1, 0, 0], threshold: 0.004, travel: 0.006}
  - name: stop button
    aliases: [stop key, stop/cancel button, cancel button, stop/reset button]
    kind: button
    model: microwave
    body: stop_button
    press: {joint: stop_button_joint, point: stop_button_press_point,
            direction: [1, 0, 0], threshold: 0.004, travel: 0.006}
  - name: cup
    aliases: [glass, mug]
    kind: graspable
    model: cup
    body: cup
    grasps:
    - {frame: side_grasp, approach: [1, 0, 0], yaw_free: true}
  - name: counter
    aliases: [table, surface, flat surface, countertop, kitchen counter, work surface]
    kind: support
    model: counter
    body: counter
    region: counter_top
