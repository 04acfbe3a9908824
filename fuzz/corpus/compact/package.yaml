package: metals
format_version: "1.1.0.202201"
dependencies:
- {path: "sbs://pattern_tile_generator.sbs", uid: "1290776979"}
resources:
- {identifier: scratch, kind: bitmap, path: textures/scratch.png}
functions:
- {identifier: half, type: float, inputs: {x: {type: float, default: 1}}, body: "=mul(get_float1('x'), 0.5)"}
---
graph: a
nodes:
- {id: t1, type: tile_generator, interface: {package: "sbs://pattern_tile_generator.sbs", graph: tile_generator, inputs: {Pattern_Input: gray}, outputs: {Output: gray, Mask: gray}, params: {X_Amount: {type: int, default: 10}, Pattern: {type: int, enum: [square, disc]}, Scale: float2, G: gradient, C: curve}}, params: {X_Amount: 4, Pattern: disc, G: [[0, 0.2], [1, [1, 0.5, 0], 0.25]], C: [[0, 0], [0.5, 0.5, [0.4, 0.3], [0.6, 0.7], lbroken, unlocked]]}}
- {id: t2, type: tile_generator, in: {Pattern_Input: t1.Mask}, params: {Scale: [2, 2], outputsize: {relative_to_parent: [1, 1]}}}
- {id: o, type: output, usage: height, in: {inputNodeOutput: t2}}
---
graph: b
nodes: []
