# Lasting effects: a cup set down on the thermos pot's closed lid, then the lid opened. The
# opening acts on the lid, not on the cup; the cup slides off, and the report says the place
# step was undone by the opening.
directives:
- add_model:
    name: counter
    file: package://manualplan/counter.sdf
- add_weld:
    parent: world
    child: counter::counter
    X_PC: {translation: [0.75, 0.0, 0.78]}
- add_model:
    name: thermos_pot
    file: package://manualplan/thermos_pot.sdf
- add_weld:
    parent: counter::top_surface
    child: thermos_pot::body
    X_PC: {translation: [0.02, -0.1, 0.0]}
- add_model:
    name: cup
    file: package://manualplan/cup.sdf
    default_free_body_pose: {cup: {translation: [0.6, -0.38, 0.78]}}

manualplan:
  robot:
    base: [0.0, 0.0, 0.0]
    joints: {torso_lift_joint: 0.2}
  regions:
    lid_top:
      frame: thermos_pot::lid
      center: [-0.1, 0.0, 0.03]
      size: [0.08, 0.08, 0.03]
  elements:
  - name: lid
    aliases: [pot lid]
    kind: hinge
    model: thermos_pot
    body: lid
    places: {on: lid_top}
    hinge:
      joint: lid_hinge
      open_threshold: 1.0
      closed_threshold: 0.05
      handle: {frame: lid_handle, approach: [1, 0, 0]}
  - name: cup
    kind: graspable
    model: cup
    body: cup
    grasps:
    - {frame: side_grasp, approach: [1, 0, 0], yaw_free: true}
