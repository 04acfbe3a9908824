graph: ColorPicker
params:
  Fuzziness: {type: float, default: 0.1, min: 0.009999999776482582, max: 1, step: 0.009999999776482582, widget: slider, label: Fuzziness}
  Color: {type: float3, default: [0.501961, 0.501961, 0.501961], min: 0, max: 1, clamp: true, widget: color}
  Padding: {type: float, min: 0, max: 1, step: 0.009999999776482582, clamp: true, widget: slider, label: Padding}
nodes:
- {id: uniform_1, type: uniform, params: {outputcolor: "=vector4(get_float3('Color'), 1.0)"}}
- {id: input_color_1, type: input_color, params: {identifier: Input, default: [0, 0, 0, 0], outputsize: {relative_to_parent: [0, 0]}}}
- {id: difference_1, type: difference, in: {Foreground: input_color_1, Background: uniform_1}}
- {id: grayscaleconversion_1, type: grayscaleconversion, in: {input1: difference_1}}
- {id: levels_1, type: levels, in: {input1: grayscaleconversion_1}, params: {levelinhigh: "=get_float1('Fuzziness')", leveloutlow: [1, 1, 1, 0], levelouthigh: [0, 0, 0, 1]}}
- {id: blur_1, type: blur, in: {input1: levels_1}, params: {intensity: "=mul(get_float1('Padding'), 0.25)"}}
- {id: histogram_scan_1, type: histogram_scan, in: {Input_1: blur_1}, params: {Position: "=v1 = 0.5; add(v1, mul(v1, get_float1('Padding')))", Contrast: "=mul(get_float1('Padding'), 0.5)"}}
- {id: output_1, type: output, usage: baseColor, identifier: Mask, in: {inputNodeOutput: histogram_scan_1}}
