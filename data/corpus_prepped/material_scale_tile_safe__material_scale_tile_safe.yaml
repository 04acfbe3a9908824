graph: material_scale_tile_safe
doc: "Quickly scale a material up or down while blending edges"
params:
  Scale: {type: float, default: 1, min: 0, max: 2, step: 0.009999999776482582, widget: slider}
  Mask_Warping: {type: float, default: 50, min: 0, max: 100, step: 0.009999999776482582, widget: slider, label: "Mask Warping"}
  Mask_Precision: {type: float, default: 0.5, min: 0, max: 1, step: 0.009999999776482582, clamp: true, widget: slider, label: "Mask Precision"}
nodes:
- {id: valueprocessor_1, type: valueprocessor, params: {function: "=v1 = div(1.0, get_float1('Scale')); v2 = const_float1(); vector4(vector2(v1, v2), vector2(v2, v1))"}}
- {id: input_color_1, type: input_color, params: {identifier: baseColor, label: "Base Color", default: [0, 0, 0, 0], outputsize: {relative_to_parent: [0, 0]}, pixelratio: stretch, tiling: none}}
- {id: transformation_1, type: transformation, values: {"#input": float4}, in: {input1: input_color_1, "#input": valueprocessor_1}, params: {matrix22: "=get_float4('#input')"}}
- {id: input_color_2, type: input_color, params: {identifier: normal, label: Normal, default: [0, 0, 0, 0], outputsize: {relative_to_parent: [0, 0]}, pixelratio: stretch, tiling: none}}
- {id: transformation_5, type: transformation, values: {"#input": float4}, in: {input1: input_color_2, "#input": valueprocessor_1}, params: {matrix22: "=get_float4('#input')"}}
- {id: input_grayscale_1, type: input_grayscale, params: {identifier: roughness, label: Roughness, outputsize: {relative_to_parent: [0, 0]}, pixelratio: stretch, tiling: none}}
- {id: transformation_2, type: transformation, values: {"#input": float4}, in: {input1: input_grayscale_1, "#input": valueprocessor_1}, params: {matrix22: "=get_float4('#input')"}}
- {id: input_grayscale_2, type: input_grayscale, params: {identifier: metallic, label: Metallic, outputsize: {relative_to_parent: [0, 0]}, pixelratio: stretch, tiling: none}}
- {id: transformation_6, type: transformation, values: {"#input": float4}, in: {input1: input_grayscale_2, "#input": valueprocessor_1}, params: {matrix22: "=get_float4('#input')"}}
- {id: input_grayscale_3, type: input_grayscale, params: {identifier: height, label: Height, outputsize: {relative_to_parent: [0, 0]}, pixelratio: stretch, tiling: none}}
- {id: transformation_3, type: transformation, values: {"#input": float4}, in: {input1: input_grayscale_3, "#input": valueprocessor_1}, params: {matrix22: "=get_float4('#input')"}}
- {id: valueprocessor_2, type: valueprocessor, params: {function: "=get_float1('Mask_Warping')"}}
- {id: valueprocessor_3, type: valueprocessor, params: {function: "=get_float1('Mask_Precision')"}}
- {id: make_it_tile_photo_1, type: make_it_tile_photo, values: {"#precision": float, "#warping": float}, in: {Source: transformation_1, "#precision": valueprocessor_3, "#warping": valueprocessor_2}, params: {Mask_Warping_H: "=get_float1('#warping')", Mask_Warping_V: "=get_float1('#warping')", Mask_Precision_H: "=get_float1('#precision')", Mask_Precision_V: "=get_float1('#precision')"}}
- {id: make_it_tile_photo_grayscale_2, type: make_it_tile_photo_grayscale, values: {"#precision": float, "#warping": float}, in: {Source: transformation_3, "#precision": valueprocessor_3, "#warping": valueprocessor_2}, params: {Mask_Warping_H: "=get_float1('#warping')", Mask_Warping_V: "=get_float1('#warping')", Mask_Precision_H: "=get_float1('#precision')", Mask_Precision_V: "=get_float1('#precision')"}}
- {id: make_it_tile_photo_2, type: make_it_tile_photo, values: {"#precision": float, "#warping": float}, in: {Source: transformation_5, "#precision": valueprocessor_3, "#warping": valueprocessor_2}, params: {Mask_Warping_H: "=get_float1('#warping')", Mask_Warping_V: "=get_float1('#warping')", Mask_Precision_H: "=get_float1('#precision')", Mask_Precision_V: "=get_float1('#precision')"}}
- {id: make_it_tile_photo_grayscale_3, type: make_it_tile_photo_grayscale, values: {"#precision": float, "#warping": float}, in: {Source: transformation_2, "#precision": valueprocessor_3, "#warping": valueprocessor_2}, params: {Mask_Warping_H: "=get_float1('#warping')", Mask_Warping_V: "=get_float1('#warping')", Mask_Precision_H: "=get_float1('#precision')", Mask_Precision_V: "=get_float1('#precision')"}}
- {id: make_it_tile_photo_grayscale_4, type: make_it_tile_photo_grayscale, values: {"#precision": float, "#warping": float}, in: {Source: transformation_6, "#precision": valueprocessor_3, "#warping": valueprocessor_2}, params: {Mask_Warping_H: "=get_float1('#warping')", Mask_Warping_V: "=get_float1('#warping')", Mask_Precision_H: "=get_float1('#precision')", Mask_Precision_V: "=get_float1('#precision')"}}
- {id: output_1, type: output, usage: baseColor, identifier: baseColor, in: {inputNodeOutput: make_it_tile_photo_1}, params: {label: "Base Color", group: Material}}
- {id: output_2, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: make_it_tile_photo_2}, params: {label: Normal, group: Material}}
- {id: output_3, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: make_it_tile_photo_grayscale_3}, params: {label: Roughness, group: Material}}
- {id: output_4, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: make_it_tile_photo_grayscale_4}, params: {label: Metallic, group: Material}}
- {id: output_5, type: output, usage: height, identifier: height, in: {inputNodeOutput: make_it_tile_photo_grayscale_2}, params: {label: Height, group: Material}}
