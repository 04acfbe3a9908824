graph: RuntimeExample
doc: "Example graph used in runtime example scenes."
params:
  hue: {type: float, min: 0, max: 0.5, step: 0.009999999776482582, clamp: true, widget: slider, label: Hue, group: Tiles, doc: "Hue for the tiles."}
  scale: {type: int, default: 8, min: 2, max: 32, step: 1, clamp: true, widget: slider, label: Scale, group: Tiles, doc: "Scale for the tile pattern."}
  text: {type: string, default: Test, widget: text, label: Text, group: Text, doc: "Text shown."}
  strokeWidth: {type: float, default: 0.2, min: 0, max: 1, step: 0.009999999776482582, clamp: true, widget: slider, label: "Stroke Width", group: Text, doc: "Width for the text character stroke."}
  textPosition: {type: float2, min: -1, max: 1, step: 0.009999999776482582, clamp: true, widget: slider, label: Position, group: Text, doc: "Position for the text."}
  tileRough: {type: float, min: 0, max: 1, step: 0.009999999776482582, clamp: true, widget: slider, label: Tile, group: Rough, doc: "Roughness for tiles."}
  rough: {type: float, default: 0.6, min: 0, max: 1, step: 0.009999999776482582, clamp: true, widget: slider, label: Mortar, group: Rough, doc: "Roughness value for the mortar."}
  tileMetallic: {type: float, min: 0, max: 1, step: 0.009999999776482582, clamp: true, widget: slider, label: Tile, group: Metallic, doc: "Metallic value for tiles."}
  metallic: {type: float, min: 0, max: 1, step: 0.009999999776482582, clamp: true, widget: slider, label: Mortar, group: Metallic, doc: "Metallic value for the mortar."}
nodes:
- {id: uniform_1, type: uniform, params: {colorswitch: false, outputcolor: "=get_float1('metallic')", outputsize: {absolute: [3, 3]}}}
- {id: cells_2_1, type: cells_2, params: {scale: "=get_integer1('scale')"}}
- {id: flood_fill_1, type: flood_fill, in: {mask: cells_2_1}}
- {id: flood_fill_to_random_color_1, type: flood_fill_to_random_color, in: {input: flood_fill_1.output}}
- {id: hsl_1, type: hsl, in: {input1: flood_fill_to_random_color_1}, params: {hue: "=get_float1('hue')"}}
- {id: text_1, type: text, params: {text: "=get_string('text')", fontdata: "Arial Unicode MS|Regular", position: "=get_float2('textPosition')"}}
- {id: flood_fill_2, type: flood_fill, in: {mask: text_1}}
- {id: flood_fill_to_random_color_2, type: flood_fill_to_random_color, in: {input: flood_fill_2.output}}
- {id: uniform_2, type: uniform, params: {outputsize: {absolute: [3, 3]}}}
- {id: gradient_1, type: gradient, in: {input1: cells_2_1}}
- {id: blend_1, type: blend, in: {source: hsl_1, destination: gradient_1, opacity: cells_2_1}, params: {blendingmode: switch}}
- {id: shape_stroke_grayscale_1, type: "sbs://shape_stroke.sbs/shape_stroke_grayscale", interface: {package: "sbs://shape_stroke.sbs", graph: shape_stroke_grayscale, inputs: {input: variant}, outputs: {output: color, mask: gray}, params: {width: float}}, in: {input: text_1}, params: {width: "=get_float1('strokeWidth')"}}
- {id: blend_4, type: blend, in: {source: shape_stroke_grayscale_1.output, destination: uniform_2}, params: {outputsize: {relative_to_parent: [0, 0]}}}
- {id: grayscaleconversion_1, type: grayscaleconversion, in: {input1: blend_4}, params: {channelsweights: [1, 0, 0, 0], alphamult: true}}
- {id: rgb_a_merge_1, type: rgb_a_merge, in: {RGB: flood_fill_to_random_color_2, A: text_1}}
- {id: blend_2, type: blend, in: {source: uniform_2, destination: rgb_a_merge_1, opacity: grayscaleconversion_1}, params: {outputsize: {relative_to_parent: [0, 0]}}}
- {id: blend_3, type: blend, in: {source: blend_2, destination: blend_1}}
- {id: output_1, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: blend_3}, params: {label: "Base Color", group: Material}}
- {id: invert_grayscale_1, type: invert_grayscale, in: {Source: grayscaleconversion_1}}
- {id: flood_fill_to_random_grayscale_1, type: flood_fill_to_random_grayscale, in: {input: flood_fill_1.output}}
- {id: blend_5, type: blend, in: {source: invert_grayscale_1, destination: flood_fill_to_random_grayscale_1}, params: {blendingmode: min}}
- {id: blend_6, type: blend, in: {source: text_1, destination: blend_5}, params: {blendingmode: max}}
- {id: normal_1, type: normal, in: {input1: blend_6}, params: {input2alpha: false}}
- {id: output_2, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_1}, params: {label: Normal, group: Material}}
- {id: blend_7, type: blend, in: {source: invert_grayscale_1, destination: cells_2_1}, params: {blendingmode: min}}
- {id: blend_8, type: blend, in: {source: text_1, destination: blend_7}, params: {blendingmode: max}}
- {id: uniform_3, type: uniform, params: {colorswitch: false, outputcolor: "=get_float1('tileMetallic')", outputsize: {absolute: [3, 3]}}}
- {id: blend_9, type: blend, in: {source: uniform_3, destination: uniform_1, opacity: blend_8}, params: {outputsize: {relative_to_parent: [0, 0]}}}
- {id: output_4, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: blend_9}, params: {label: Metallic, group: Material}}
- {id: uniform_4, type: uniform, params: {colorswitch: false, outputcolor: "=get_float1('tileRough')", outputsize: {absolute: [3, 3]}}}
- {id: uniform_5, type: uniform, params: {colorswitch: false, outputcolor: "=get_float1('rough')", outputsize: {absolute: [3, 3]}}}
- {id: blend_10, type: blend, in: {source: uniform_4, destination: uniform_5, opacity: blend_8}, params: {outputsize: {relative_to_parent: [0, 0]}}}
- {id: output_3, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: blend_10}, params: {label: Roughness, group: Material}}
