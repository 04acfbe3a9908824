graph: quick_height
params:
  preview_mat_outputs: {type: bool, widget: buttons, label: "Preview material outputs", doc: "Enable basic material preview outputs."}
  base_colour: {type: float4, default: [0.75, 0.75, 0.75, 1], min: 0, max: 1, clamp: true, widget: color, label: "Base colour", group: "Preview material"}
  roughness: {type: float, default: 0.5, min: 0, max: 1, step: 0.009999999776482582, clamp: true, widget: slider, label: Roughness, group: "Preview material"}
  metallic: {type: float, min: 0, max: 1, step: 0.009999999776482582, clamp: true, widget: slider, label: Metallic, group: "Preview material"}
  surface_size: {type: float, default: 100, min: 0, max: 1000, step: 1, widget: slider, label: "Surface size (cm)", doc: "Width or Height (whichever is the smallest) of the represented surface."}
  height_depth: {type: float, default: 3, min: 0, max: 100, step: 0.009999999776482582, widget: slider, label: "Height depth (cm)", doc: "Height depth of the surface."}
  normal_format: {type: int, widget: dropdownlist, label: "Normal format", doc: "Flip the normal Green Channel", items: [[0, DirectX], [1, OpenGL]]}
  normal_sampling: {type: int, widget: dropdownlist, label: "Normal sampling", items: [[0, Standard], [1, Sobel]]}
  RTAO: {type: bool, default: true, widget: buttons, doc: "Enable RTAO instead of HBAO."}
  RTAO_samples: {type: int, default: 128, min: 1, max: 256, step: 1, widget: slider, label: "RTAO samples", doc: "Number of rays used to compute the Ambient Occlusion."}
  RTAO_distribution: {type: int, widget: dropdownlist, label: "RTAO distribution", doc: "Distribution of the rays.Cosine produces a physically accurate result.", items: [[0, Cosine], [1, Uniform]]}
  RTAO_max_distance: {type: float, default: 0.5, min: 0, max: 1, step: 0.0010000000474974513, widget: slider, label: "RTAO maximum distance", doc: "Sets the maximum distance rays can travel to be occluded."}
  RTAO_spread_angle: {type: float, default: 1, min: 0.0010000000474974513, max: 1, step: 0.009999999776482582, clamp: true, widget: slider, label: "RTAO spread angle", doc: "Sets the spreading angle for the rays to be shot at. A value of 1 is a full hemisphere."}
  HBAO_radius: {type: float, default: 1, min: 0, max: 1, step: 0.009999999776482582, clamp: true, widget: slider, label: "HBAO radius", doc: "Adjusts the Ambient Occlusion radius. Corresponds to the \"Max Occluder Distance\" parameter in the bakers.\nA value of 1 equals to the largest border of the image."}
  HBAO_samples: {type: int, default: 16, widget: dropdownlist, label: "HBAO quality", items: [[4, "4 samples"], [8, "8 samples"], [16, "16 samples"]]}
nodes:
- {id: input_grayscale_1, type: input_grayscale, params: {identifier: height, label: "Height input", outputsize: {relative_to_parent: [0, 0]}, pixelratio: stretch, tiling: none}}
- {id: height_to_normal_world_units_2_1, type: height_to_normal_world_units_2, in: {input: input_grayscale_1}, params: {normal_format: "=get_integer1('normal_format')", sampling: "=get_integer1('normal_sampling')", surface_size: "=get_float1('surface_size')", height_depth: "=get_float1('height_depth')"}}
- {id: output_1, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: height_to_normal_world_units_2_1}, params: {label: Normal, group: Material}}
- {id: output_2, type: output, usage: height, identifier: height, in: {inputNodeOutput: input_grayscale_1}, params: {label: "Height passthrough", group: Material}}
- {id: uniform_1, type: uniform, params: {outputcolor: "=get_float4('base_colour')"}}
- {id: uniform_2, type: uniform, params: {colorswitch: false, outputcolor: "=get_float1('roughness')"}}
- {id: uniform_3, type: uniform, params: {colorswitch: false, outputcolor: "=get_float1('metallic')"}}
- {id: output_4, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: uniform_1}, params: {label: "Base Color", group: Material}}
- {id: output_5, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: uniform_2}, params: {label: Roughness, group: Material}}
- {id: output_6, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: uniform_3}, params: {label: Metallic, group: Material}}
