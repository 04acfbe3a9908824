graph: rusty_metal
doc: "Rust on metal"
params:
  rust: {type: float, default: 0.4, min: 0, max: 1, widget: slider}
base_params: {outputsize: {absolute: [9, 9]}, format: float16}
nodes:
- {id: n1, type: input_color, params: {identifier: albedo, default: [0.5, 0.4, 0.3, 1]}}
- {id: n2, type: input_grayscale, params: {identifier: mask, default: "=mul(get_float1('rust'), 0.5)"}}
- {id: n3, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: n1}, comment: "final # color"}
- {id: n4, type: output, usage: roughness, in: {inputNodeOutput: n2}}
