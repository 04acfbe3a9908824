graph: EngineInitialization
doc: "Example substance used for engine initialization scenes."
params:
  hue: {type: float, default: 0.5, min: 0, max: 1, step: 0.009999999776482582, clamp: true, widget: slider, label: Hue, doc: "Hue of the material."}
  disorder: {type: float, min: 0, max: 1, step: 0.009999999776482582, widget: slider, label: Disorder, doc: "Disorder of the perlin noise."}
  scale: {type: float, default: 0.5, min: 0, max: 1, step: 0.009999999776482582, clamp: true, widget: slider, label: Scale, doc: "Scale for the pattern's star."}
nodes:
- {id: uniform_1, type: uniform, params: {colorswitch: false, outputsize: {absolute: [8, 8]}}}
- {id: output_4, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: uniform_1}, params: {label: Metallic, group: Material}}
- {id: perlin_noise_1, type: perlin_noise, params: {disorder: "=get_float1('disorder')"}}
- {id: uniform_2, type: uniform, params: {outputsize: {absolute: [1, 1]}}}
- {id: uniform_3, type: uniform, params: {outputcolor: [1, 0, 0, 1], outputsize: {absolute: [1, 1]}}}
- {id: invert_grayscale_1, type: invert_grayscale, in: {Source: perlin_noise_1}}
- {id: uniform_4, type: uniform, params: {colorswitch: false, outputsize: {absolute: [1, 1]}}}
- {id: uniform_5, type: uniform, params: {colorswitch: false, outputcolor: [1, 1, 1, 1], outputsize: {absolute: [1, 1]}}}
- {id: blend_7, type: blend, in: {source: uniform_5, opacity: invert_grayscale_1}, params: {outputsize: {relative_to_parent: [0, 0]}}}
- {id: star_1, type: star, params: {scale: "=get_float1('scale')"}}
- {id: shape_stroke_grayscale_1, type: "sbs://shape_stroke.sbs/shape_stroke_grayscale", interface: {package: "sbs://shape_stroke.sbs", graph: shape_stroke_grayscale, inputs: {input: variant}, outputs: {output: color, mask: gray}}, in: {input: star_1}}
- {id: blend_3, type: blend, in: {source: uniform_3, destination: uniform_2, opacity: star_1}, params: {outputsize: {relative_to_parent: [0, 0]}}}
- {id: blend_1, type: blend, in: {source: uniform_3, destination: blend_3, opacity: perlin_noise_1}, params: {outputsize: {relative_to_parent: [0, 0]}}}
- {id: blend_2, type: blend, in: {source: uniform_2, destination: blend_1, opacity: shape_stroke_grayscale_1.mask}, params: {outputsize: {relative_to_parent: [0, 0]}}}
- {id: hsl_1, type: hsl, in: {input1: blend_2}, params: {hue: "=get_float1('hue')"}}
- {id: output_1, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: hsl_1}, params: {label: "Base Color", group: Material}}
- {id: blend_5, type: blend, in: {source: uniform_5, destination: star_1, opacity: perlin_noise_1}, params: {outputsize: {relative_to_parent: [0, 0]}}}
- {id: blend_4, type: blend, in: {source: uniform_4, destination: blend_5, opacity: shape_stroke_grayscale_1.mask}, params: {outputsize: {relative_to_parent: [0, 0]}}}
- {id: normal_1, type: normal, in: {input1: blend_4}, params: {input2alpha: false}}
- {id: output_2, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_1}, params: {label: Normal, group: Material}}
- {id: blend_8, type: blend, in: {source: uniform_4, destination: blend_7, opacity: star_1}, params: {outputsize: {relative_to_parent: [0, 0]}}}
- {id: blend_6, type: blend, in: {source: uniform_5, destination: blend_8, opacity: shape_stroke_grayscale_1.mask}, params: {outputsize: {relative_to_parent: [0, 0]}}}
- {id: transformation_1, type: transformation, in: {input1: blend_6}, params: {outputsize: {absolute: [8, 8]}}}
- {id: output_3, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: transformation_1}, params: {label: Roughness, group: Material}}
