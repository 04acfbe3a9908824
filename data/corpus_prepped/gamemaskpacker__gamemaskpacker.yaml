graph: GameMaskPacker
params:
  Engine: {type: bool, widget: buttons, label: Engine}
  useEmissive: {type: bool, widget: buttons, label: "Use Emissive"}
base_params: {format: {absolute: uint16}}
nodes:
- {id: input_color_1, type: input_color, params: {identifier: baseColor_input, label: "Base Color"}}
- {id: safe_transform_1, type: safe_transform, in: {input: input_color_1}}
- {id: output_1, type: output, usage: baseColor, identifier: baseColor, in: {inputNodeOutput: safe_transform_1}, params: {label: "Base Color"}}
- {id: input_color_2, type: input_color, params: {identifier: normal_input, label: Normal, default: [0.5, 0.5, 1, 1]}}
- {id: safe_transform_2, type: safe_transform, in: {input: input_color_2}}
- {id: output_2, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: safe_transform_2}, params: {label: Normal}}
- {id: input_grayscale_1, type: input_grayscale, params: {identifier: roughness_input, label: Roughness, default: 0.5}}
- {id: safe_transform_grayscale_1, type: safe_transform_grayscale, in: {input: input_grayscale_1}}
- {id: input_grayscale_2, type: input_grayscale, params: {identifier: height_input, label: Height, default: 0.5}}
- {id: safe_transform_grayscale_3, type: safe_transform_grayscale, in: {input: input_grayscale_2}}
- {id: input_grayscale_3, type: input_grayscale, params: {identifier: metallic_input, label: Metallic}}
- {id: safe_transform_grayscale_2, type: safe_transform_grayscale, in: {input: input_grayscale_3}}
- {id: output_4, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: safe_transform_grayscale_1}, params: {label: Roughness}}
- {id: output_5, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: safe_transform_grayscale_2}, params: {label: Metallic}}
- {id: output_8, type: output, usage: height, identifier: height, in: {inputNodeOutput: safe_transform_grayscale_3}, params: {label: Height}}
