graph: TimelineExample
doc: "Substance used in Timeline example scenes."
params:
  logoOffset: {type: float2, default: [0, -0.5], min: -0.5, max: 0.5, step: 0.009999999776482582, widget: slider, label: Offset, group: Logo, doc: "Offset for the logo, from the center of the texture."}
  logoMatrix: {type: float4, default: [2, 0, 0, 2], min: 0, max: 1, widget: transformation, label: Matrix, group: Logo, doc: "Matrix controlling the logo's rotation and scaling."}
  text: {type: string, default: "3:33", widget: text, label: Text, group: Text, doc: "Text shown on the texture."}
  textOpacity: {type: float, default: 1, min: 0, max: 1, step: 0.009999999776482582, clamp: true, widget: slider, label: Opacity, group: Text, doc: "Opacity for the shown text."}
  color: {type: float4, default: [0, 0, 0, 1], min: 0, max: 1, clamp: true, widget: color, label: Base, group: Color, doc: "Base color for the texture."}
  textColor: {type: float4, default: [1, 0, 0, 1], min: 0, max: 1, clamp: true, widget: color, label: Text, group: Color, doc: "Color for the shown text."}
  rough: {type: float, default: 1, min: 0, max: 1, step: 0.009999999776482582, clamp: true, widget: slider, label: Base, group: Rough, doc: "Base rough value for the texxture."}
  textRough: {type: float, default: 1, min: 0, max: 1, step: 0.009999999776482582, clamp: true, widget: slider, label: Text, group: Rough, doc: "Rough value for the shown text."}
  logoRough: {type: float, default: 1, min: 0, max: 1, step: 0.009999999776482582, clamp: true, widget: slider, label: Logo, group: Rough, doc: "Rough value for the displayed brand logo. If no logo texture is referenced, this will not affect anything."}
  metallic: {type: float, min: 0, max: 1, step: 0.009999999776482582, clamp: true, widget: slider, label: Base, group: Metallic, doc: "Base metallic value for the texture."}
  textMetallic: {type: float, min: 0, max: 1, step: 0.009999999776482582, clamp: true, widget: slider, label: Text, group: Metallic, doc: "Metallic value for the shown text."}
  logoMetallic: {type: float, min: 0, max: 1, step: 0.009999999776482582, clamp: true, widget: slider, label: Logo, group: Metallic, doc: "Metallic value for the displayed brand logo. If no logo texture is referenced, this will not affect anything."}
nodes:
- {id: uniform_1, type: uniform, params: {colorswitch: false, outputcolor: "=get_float1('rough')", outputsize: {absolute: [3, 3]}}}
- {id: text_1, type: text, params: {text: "=get_string('text')", fontdata: "Arial|Regular", fontsize: 0.3}}
- {id: uniform_2, type: uniform, params: {outputcolor: "=get_float4('color')", outputsize: {absolute: [3, 3]}}}
- {id: uniform_3, type: uniform, params: {outputcolor: "=get_float4('textColor')", outputsize: {absolute: [3, 3]}}}
- {id: blend_1, type: blend, in: {source: uniform_3, opacity: text_1}, params: {outputsize: {relative_to_parent: [0, 0]}}}
- {id: blend_2, type: blend, in: {source: blend_1, destination: uniform_2}, params: {opacitymult: "=get_float1('textOpacity')", outputsize: {relative_to_parent: [0, 0]}}}
- {id: uniform_4, type: uniform, params: {colorswitch: false, outputcolor: "=get_float1('textRough')", outputsize: {absolute: [3, 3]}}}
- {id: blend_3, type: blend, in: {source: uniform_4, destination: uniform_1, opacity: text_1}, params: {outputsize: {relative_to_parent: [0, 0]}}}
- {id: input_color_1, type: input_color, params: {identifier: logo, label: Logo, default: [0, 0, 0, 0], outputsize: {relative_to_parent: [0, 0]}, pixelratio: stretch, tiling: none}}
- {id: transformation_1, type: transformation, in: {input1: input_color_1}, params: {matrix22: "=get_float4('logoMatrix')", offset: "=get_float2('logoOffset')", tiling: {absolute: none}}}
- {id: rgb_a_split_1, type: rgb_a_split, in: {RGBA: transformation_1}}
- {id: blend_4, type: blend, in: {source: text_1, destination: rgb_a_split_1.A}, params: {blendingmode: max, outputsize: {relative_to_parent: [0, 0]}}}
- {id: normal_1, type: normal, in: {input1: blend_4}, params: {input2alpha: false}}
- {id: output_2, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_1}, params: {label: Normal, group: Material}}
- {id: blend_5, type: blend, in: {source: rgb_a_split_1.RGB, destination: blend_2, opacity: rgb_a_split_1.A}}
- {id: output_1, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: blend_5}, params: {label: "Base Color", group: Material}}
- {id: uniform_5, type: uniform, params: {colorswitch: false, outputcolor: "=get_float1('logoRough')", outputsize: {absolute: [3, 3]}}}
- {id: blend_6, type: blend, in: {source: uniform_5, destination: blend_3, opacity: rgb_a_split_1.A}, params: {outputsize: {relative_to_parent: [0, 0]}}}
- {id: output_3, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: blend_6}, params: {label: Roughness, group: Material}}
- {id: uniform_6, type: uniform, params: {colorswitch: false, outputcolor: "=get_float1('logoMetallic')", outputsize: {absolute: [3, 3]}}}
- {id: uniform_7, type: uniform, params: {colorswitch: false, outputcolor: "=get_float1('textMetallic')", outputsize: {absolute: [3, 3]}}}
- {id: uniform_8, type: uniform, params: {colorswitch: false, outputcolor: "=get_float1('metallic')", outputsize: {absolute: [3, 3]}}}
- {id: blend_7, type: blend, in: {source: uniform_7, destination: uniform_8, opacity: text_1}, params: {outputsize: {relative_to_parent: [0, 0]}}}
- {id: blend_8, type: blend, in: {source: uniform_6, destination: blend_7, opacity: rgb_a_split_1.A}, params: {outputsize: {relative_to_parent: [0, 0]}}}
- {id: output_4, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: blend_8}, params: {label: Metallic, group: Material}}
