# Text 2 ("how to operate"): a single-serve coffee maker on a counter, a K-Cup and a coffee
# cup beside it. The tank cover starts closed; the water marking button releases it (step 6
# of the manual: "the hot water tank will open automatically"), a cause the manifest declares.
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
    name: coffee_maker
    file: package://manualplan/coffee_maker.sdf
- add_weld:
    parent: counter::top_surface
    child: coffee_maker::body
    X_PC: {translation: [-0.05, -0.1, 0.0]}
- add_model:
    name: kcup
    file: package://manualplan/kcup.sdf
    default_free_body_pose: {kcup: {translation: [0.6, -0.4, 0.78]}}
- add_model:
    name: coffee_cup
    file: package://manualplan/coffee_cup.sdf
    default_free_body_pose: {coffee_cup: {translation: [0.6, -0.58, 0.78]}}

manualplan:
  robot:
    base: [-0.15, 0.0, 0.0]   # back from the counter: at x = 0 the ready arm rests on the facing
    joints: {torso_lift_joint: 0.2}
  causes:
  - when: water marking button        # pressed past its threshold, it releases the cover's latch
    opens: Hot Water Tank cover       # and the cover springs open to its stop
  modes:
    brewing:                          # "Do not lift the handle while brewing"
      aliases: [brew cycle, in operation, operating, in use]
      starts: BREWNOW button
      lasts: 60                       # s: a cup's brew cycle
  regions:
    kcup_housing:
      frame: coffee_maker::kcup_housing
      size: [0.05, 0.05, 0.02]
    dispense_area:
      frame: coffee_maker::dispense_area
      size: [0.03, 0.03, 0.03]
    drip_tray_top:
      frame: coffee_maker::dispense_area
      size: [0.1, 0.12, 0.03]
    hot_water_tank:
      frame: coffee_maker::hot_water_tank
      size: [0.14, 0.07, 0.2]
    counter_top:
      frame: counter::top_surface
      size: [0.56, 1.36, 0.03]
  elements:
  - name: Brewer
    aliases: [coffee maker, coffee brewer, brewing system, machine]
    kind: fixed
    model: coffee_maker
    body: body
  - name: protective sheet
    aliases: [protective film, sheet, film, packaging]
    kind: not_modelled
    model: coffee_maker
    body: body
    note: the brewer comes unwrapped; there is no sheet to take off
  - name: front facing
    aliases: [facing, brewer handle, front handle]
    kind: lift_part
    model: coffee_maker
    body: front_facing
    lift:
      joint: front_facing_hinge
      up_threshold: 1.3
      down_threshold: 0.05
      handle: {frame: facing_handle_grasp, approach: [1, 0, 0]}
  - name: K-Cup Assembly Housing
    aliases: [K-Cup housing, housing, K-Cup holder, assembly housing, K-Cup assembly]
    kind: receptacle
    model: coffee_maker
    body: body
    region: kcup_housing
  - name: K-Cup
    aliases: [K-Cup portion pack, portion pack, pack, pod, coffee pod]
    kind: graspable
    model: kcup
    body: kcup
    grasps:
    - {frame: top_grasp, approach: [1, 0, 0], yaw_free: true}
  - name: Hot Water Tank
    aliases: [water tank, tank, reservoir]
    kind: receptacle
    model: coffee_maker
    body: body
    region: hot_water_tank
  - name: Hot Water Tank cover
    aliases: [tank cover, water tank cover, cover]
    kind: hinge
    model: coffee_maker
    body: tank_cover
    hinge:
      joint: tank_cover_hinge
      open_threshold: 0.6
      closed_threshold: 0.05
      handle: {frame: tank_cover_handle_grasp, approach: [1, 0, 0]}
      push: {point: tank_cover_push_point, direction: [1, 0, 0]}
  - name: BREWNOW button
    aliases: [brew button, brew now button, brew key]
    kind: button
    model: coffee_maker
    body: brew_button
    press: {joint: brew_button_joint, point: brew_button_press_point,
            direction: [1, 0, 0], threshold: 0.004, travel: 0.006}
  - name: water marking button
    aliases: [water marking key, marking button, water button]
    kind: button
    model: coffee_maker
    body: water_marking_button
    press: {joint: water_marking_button_joint, point: water_marking_button_press_point,
            direction: [1, 0, 0], threshold: 0.004, travel: 0.006}
  - name: drip tray
    aliases: [tray]
    kind: support
    model: coffee_maker
    body: drip_tray
    region: drip_tray_top
  - name: dispense area
    aliases: [dispensing area, brew area]
    kind: region
    model: coffee_maker
    body: drip_tray
    region: dispense_area
  - name: coffee cup
    aliases: [cup, mug, coffee mug]
    kind: graspable
    model: coffee_cup
    body: coffee_cup
    grasps:
    - {frame: side_grasp, approach: [1, 0, 0], yaw_free: true}
  - name: counter
    aliases: [table, surface, flat surface, countertop, kitchen counter, work surface]
    kind: support
    model: counter
    body: counter
    region: counter_top
