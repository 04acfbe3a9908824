package: "Unsaved Package"
dependencies:
- {path: "sbs://functions.sbs", uid: "1290776887"}
- {path: "sbs://shape_mapper.sbs", uid: "1280489006"}
---
graph: AnimatedExample
doc: "Example showcasing time based rendering."
params:
  armColor: {type: float4, default: [1, 0, 0, 1], min: 0, max: 1, clamp: true, widget: color, label: Arm, group: Color, doc: "Color for the clock's arm."}
  metallic: {type: float, min: 0, max: 1, step: 0.009999999776482582, clamp: true, widget: slider, label: Base, group: Metallic, doc: "Base metallic value."}
  faceMetallic: {type: float, default: 0.5, min: 0, max: 1, step: 0.009999999776482582, clamp: true, widget: slider, label: Face, group: Metallic, doc: "Metallic value for the clock's face and arm."}
  rough: {type: float, default: 1, min: 0, max: 1, step: 0.009999999776482582, clamp: true, widget: slider, label: Base, group: Rough, doc: "Base roughness value."}
  faceRough: {type: float, default: 0.5, min: 0, max: 1, step: 0.009999999776482582, clamp: true, widget: slider, label: Face, group: Rough, doc: "Roughness value for the clock face and arm."}
nodes:
- {id: uniform_1, type: uniform, params: {colorswitch: false, outputcolor: "=get_float1('faceMetallic')", outputsize: {absolute: [3, 3]}}}
- {id: uniform_2, type: uniform, params: {colorswitch: false, outputcolor: "=get_float1('metallic')", outputsize: {absolute: [3, 3]}}}
- {id: uniform_3, type: uniform, params: {outputcolor: "=get_float4('armColor')", outputsize: {absolute: [3, 3]}}}
- {id: uniform_4, type: uniform, params: {colorswitch: false}}
- {id: uniform_5, type: uniform, params: {colorswitch: false, outputcolor: [1, 1, 1, 1]}}
- {id: blend_4, type: blend, in: {source: uniform_5, destination: uniform_4}, params: {maskrectangle: [0.49, 0.51, 0.1, 0.5]}}
- {id: transformation_1, type: transformation, in: {input1: blend_4}, params: {matrix22: "=v1 = 60.0; instance:float(RotationW=div(mod(get_float1('$time'), v1), v1); '#type'=118772, 'pkg:///Functions/Transforms/RotationMatrix?dependency=1290776887')", tiling: {absolute: none}}}
- {id: blend_2, type: blend, in: {source: uniform_3, opacity: transformation_1}, params: {outputsize: {relative_to_parent: [0, 0]}}}
- {id: shape_mapper_2, type: shape_mapper, in: {input: blend_4}, params: {radius: 0.6}}
- {id: blend_5, type: blend, in: {source: uniform_5, destination: uniform_4}, params: {maskrectangle: [0.45, 0.55, 0.1, 0.5]}}
- {id: shape_mapper_1, type: shape_mapper, in: {input: blend_5}, params: {pattern_amount: 4, radius: 0.6}}
- {id: blend_3, type: blend, in: {source: shape_mapper_2, destination: shape_mapper_1}, params: {blendingmode: max}}
- {id: gradient_1, type: gradient, in: {input1: blend_3}}
- {id: blend_1, type: blend, in: {source: blend_2, destination: gradient_1}}
- {id: output_1, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: blend_1}, params: {label: "Base Color", group: Material}}
- {id: blend_6, type: blend, in: {source: blend_3, destination: transformation_1}, params: {blendingmode: max, opacitymult: 0.5}}
- {id: normal_1, type: normal, in: {input1: blend_6}, params: {input2alpha: false}}
- {id: output_2, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_1}, params: {label: Normal, group: Material}}
- {id: uniform_6, type: uniform, params: {colorswitch: false, outputcolor: "=get_float1('rough')", outputsize: {absolute: [3, 3]}}}
- {id: uniform_7, type: uniform, params: {colorswitch: false, outputcolor: "=get_float1('faceRough')", outputsize: {absolute: [3, 3]}}}
- {id: blend_9, type: blend, in: {source: blend_3, destination: transformation_1}, params: {blendingmode: max}}
- {id: blend_7, type: blend, in: {source: uniform_1, destination: uniform_2, opacity: blend_9}, params: {outputsize: {relative_to_parent: [0, 0]}}}
- {id: output_4, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: blend_7}, params: {label: Metallic, group: Material}}
- {id: blend_8, type: blend, in: {source: uniform_7, destination: uniform_6, opacity: blend_9}, params: {outputsize: {relative_to_parent: [0, 0]}}}
- {id: output_3, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: blend_8}, params: {label: Roughness, group: Material}}
