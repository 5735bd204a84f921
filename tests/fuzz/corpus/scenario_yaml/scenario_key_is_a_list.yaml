# A mapping key that is a list has no name to look up or report.
name: key_is_a_list
robot: {urdf: ../../robots/urdf/faultline_mm.urdf, pose: [0.0, 0.0, 0.0]}
? [objects, plan]
: []
