graph: pbr_base_material_extra
doc: "Used to create a base metal PBR material with options to work in metal-rough or specular-glossiness workflows. "
params:
  pbr_workflow: {type: int, widget: dropdownlist, label: "PBR Workflow", doc: "Choose between metal/rough or specular/glossiness PBR workflow", items: [[0, "Metal - Roughness"], [1, "Specular - Glossiness"]]}
  material_preset: {type: int, widget: dropdownlist, label: "Material Preset", doc: "Select the type of metal, which utilizes the appropriate measured reflectance value.", items: [[0, Custom], [1, Dielectric], [2, Gold], [3, Silver], [4, Aluminium], [5, Iron], [6, Copper], [7, Titanium], [8, Nickel], [9, Cobalt], [10, Platinum]]}
  basecolor: {type: float3, default: [0.498039, 0.498039, 0.498039], min: 0, max: 1, clamp: true, widget: color, label: "Base Color"}
  metallic: {type: float, default: 1, min: 0, max: 1, clamp: true, widget: color, label: Metallic}
  diffuse_color: {type: float3, default: [0.498039, 0.498039, 0.498039], min: 0, max: 1, clamp: true, widget: color, label: "Diffuse Color"}
  specular: {type: float3, default: [0.498039, 0.498039, 0.498039], min: 0, max: 1, clamp: true, widget: color, label: Specular}
  specular_presets: {type: int, widget: dropdownlist, label: "Specular Presets", items: [[0, Plastic], [1, Wood], [3, Stone], [2, Brick], [4, Sand], [5, Concrete], [6, Fabric], [7, "Rusted Metal"], [8, Water], [9, Ice], [10, Glass]]}
  specular_range: {type: float, default: 0.5, min: 0, max: 1, step: 0.009999999776482582, clamp: true, widget: slider, label: "Specular Range"}
  roughness: {type: float, default: 0.25098, min: 0, max: 1, clamp: true, widget: color, label: "Roughness Value", group: "Roughness - Glossiness", doc: "Set a base roughness value"}
  roughness_grunge_amount: {type: float, min: 0, max: 1, step: 0.009999999776482582, clamp: true, widget: slider, label: "Grunge Amount", group: "Roughness - Glossiness", doc: "Controls the contrast of the noise pattern"}
  glossiness: {type: float, default: 0.752941, min: 0, max: 1, clamp: true, widget: color, label: "Glossiness Value", group: "Roughness - Glossiness", doc: "Set a base value for glossiness"}
  glossiness_grunge_amount: {type: float, min: 0, max: 1, step: 0.009999999776482582, clamp: true, widget: slider, label: "Grunge Amount", group: "Roughness - Glossiness", doc: "Controls the contrast of the noise pattern"}
  grunge_tiling: {type: int, default: 1, min: 1, max: 16, step: 1, widget: slider, label: "Grunge Tiling", group: "Roughness - Glossiness"}
  grunge_custom_input: {type: bool, widget: buttons, label: "Custom Grunge Input", group: "Roughness - Glossiness"}
  normal_from_height_intensity: {type: float, default: 1, min: 0, max: 16, step: 0.009999999776482582, widget: slider, label: "Normal from Height Intensity", group: Normal}
  height_position: {type: float, default: 0.5, min: 0, max: 1, step: 0.009999999776482582, clamp: true, widget: slider, label: "Height Position", group: Height}
  height_range: {type: float, default: 0.5, min: 0, max: 1, step: 0.009999999776482582, clamp: true, widget: slider, label: "Height Range", group: Height}
  user_diffuse: {type: bool, widget: buttons, label: Diffuse, group: "User-Defined Maps"}
  user_basecolor: {type: bool, widget: buttons, label: "Base Color", group: "User-Defined Maps"}
  user_normal: {type: bool, widget: buttons, label: Normal, group: "User-Defined Maps", doc: "Add user defined normal map"}
  user_specular: {type: bool, widget: buttons, label: Specular, group: "User-Defined Maps"}
  user_glossiness: {type: bool, widget: buttons, label: Glossiness, group: "User-Defined Maps", doc: "Add user defined gloss map"}
  user_roughness: {type: bool, widget: buttons, label: Roughness, group: "User-Defined Maps", doc: "Add user defined roughness map"}
  user_metallic: {type: bool, widget: buttons, label: Metallic, group: "User-Defined Maps"}
  user_ao: {type: bool, widget: buttons, label: "Ambient Occlusion", group: "User-Defined Maps", doc: "Add user defined ambient occlusion map"}
  user_height: {type: bool, widget: buttons, label: Height, group: "User-Defined Maps", doc: "Add user defined height map"}
  user_aniso_level: {type: bool, widget: buttons, label: "Anisotropy Level", group: "User-Defined Maps"}
  user_aniso_angle: {type: bool, widget: buttons, label: "Anisotropy Angle", group: "User-Defined Maps"}
  user_opacity: {type: bool, widget: buttons, label: Opacity, group: "User-Defined Maps"}
  user_emissive: {type: bool, widget: buttons, label: Emissive, group: "User-Defined Maps"}
nodes:
- {id: input_color_1, type: input_color, params: {identifier: normal_input, label: Normal, default: [0, 0, 0, 0], outputsize: {relative_to_parent: [0, 0]}}}
- {id: input_grayscale_1, type: input_grayscale, params: {identifier: roughness_input, label: Roughness, outputsize: {relative_to_parent: [0, 0]}}}
- {id: uniform_1, type: uniform, params: {colorswitch: false, outputcolor: "=v1 = get_integer1('material_preset'); ifelse(eq(v1, const_int1()), get_float1('metallic'), ifelse(eq(v1, 1), 0.0, 1.0))", outputsize: {absolute: [4, 4]}}}
- {id: uniform_2, type: uniform, params: {outputcolor: "=vector4(ifelse(lreq(get_integer1('material_preset'), 1), get_float3('diffuse_color'), const_float3()), 1.0)", outputsize: {absolute: [4, 4]}}}
- {id: bnw_spots_2_1, type: bnw_spots_2}
- {id: uniform_4, type: uniform, params: {colorswitch: false, outputcolor: [0, 0, 0, 0], outputsize: {absolute: [4, 4]}, format: {absolute: uint16}}}
- {id: input_grayscale_4, type: input_grayscale, params: {identifier: height_input, label: Height, outputsize: {relative_to_parent: [0, 0]}}}
- {id: blend_6, type: blend, in: {source: input_grayscale_4, destination: uniform_4}, params: {opacitymult: "=ifelse(get_bool('user_height'), 1.0, 0.0)", outputsize: {relative_to_parent: [0, 0]}, format: {absolute: uint16}}}
- {id: histogram_range_3, type: histogram_range, in: {input: blend_6}, params: {range: "=get_float1('height_range')", position: "=get_float1('height_position')"}}
- {id: output_9, type: output, usage: height, identifier: height, in: {inputNodeOutput: histogram_range_3}, params: {label: Height, group: Material}}
- {id: normal_1, type: normal, in: {input1: blend_6}, params: {intensity: "=get_float1('normal_from_height_intensity')"}}
- {id: levels_1, type: levels, in: {input1: normal_1}, params: {leveloutlow: [0, 0, 0, 1]}}
- {id: blend_1, type: blend, in: {source: input_color_1, destination: levels_1}, params: {blendingmode: switch, opacitymult: "=ifelse(get_bool('user_normal'), 1.0, 0.0)", outputsize: {relative_to_parent: [0, 0]}}}
- {id: output_2, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: blend_1}, params: {label: Normal, group: Material}}
- {id: input_grayscale_5, type: input_grayscale, params: {identifier: grunge_input, label: "Grunge (optional)", outputsize: {relative_to_parent: [0, 0]}}}
- {id: blend_7, type: blend, in: {source: input_grayscale_5, destination: bnw_spots_2_1}, params: {blendingmode: switch, opacitymult: "=ifelse(get_bool('grunge_custom_input'), 1.0, 0.0)", outputsize: {relative_to_parent: [0, 0]}}}
- {id: safe_transform_grayscale_1, type: safe_transform_grayscale, in: {input: blend_7}, params: {tile: "=get_integer1('grunge_tiling')"}}
- {id: histogram_range_1, type: histogram_range, in: {input: safe_transform_grayscale_1}, params: {range: "=get_float1('roughness_grunge_amount')", position: "=get_float1('roughness')"}}
- {id: blend_2, type: blend, in: {source: input_grayscale_1, destination: histogram_range_1}, params: {blendingmode: switch, opacitymult: "=ifelse(get_bool('user_roughness'), 1.0, 0.0)", outputsize: {relative_to_parent: [0, 0]}}}
- {id: output_3, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: blend_2}, params: {label: Roughness, group: Material}}
- {id: uniform_5, type: uniform, params: {outputcolor: "=v1 = get_integer1('material_preset'); ifelse(eq(v1, 2), [1.0, 0.886275, 0.607843, 1.0], ifelse(eq(v1, 3), [0.988235, 0.980392, 0.960784, 1.0], ifelse(eq(v1, 4), [0.960784, 0.964706, 0.964706, 1.0], ifelse(eq(v1, 5), [0.7686, 0.7803, 0.7803, 1.0], ifelse(eq(v1, 6), [0.9803, 0.8156, 0.7529, 1.0], ifelse(eq(v1, 7), [0.7568, 0.7294, 0.6941, 1.0], ifelse(eq(v1, 8), [0.8274, 0.796, 0.745, 1.0], ifelse(eq(v1, 9), [0.8274, 0.8235, 0.8117, 1.0], ifelse(eq(v1, 10), [0.8352, 0.8156, 0.7843, 1.0], [0.0, 0.0, 0.0, 1.0])))))))))", outputsize: {absolute: [4, 4]}}}
- {id: blend_3, type: blend, in: {source: uniform_2, destination: uniform_5}, params: {blendingmode: switch, opacitymult: "=ifelse(eq(get_integer1('pbr_workflow'), 0), const_float1(), 1.0)"}}
- {id: input_color_2, type: input_color, params: {identifier: diffuse_input, label: Diffuse, default: [0, 0, 0, 0], outputsize: {relative_to_parent: [0, 0]}}}
- {id: blend_10, type: blend, in: {source: input_color_2, destination: blend_3}, params: {blendingmode: switch, opacitymult: "=ifelse(get_bool('user_diffuse'), 1.0, 0.0)", outputsize: {relative_to_parent: [0, 0]}}}
- {id: output_1, type: output, usage: baseColor, identifier: diffuse, in: {inputNodeOutput: blend_10}, params: {label: Diffuse, group: Material}}
- {id: input_grayscale_6, type: input_grayscale, params: {identifier: metallic_input, label: Metallic, outputsize: {relative_to_parent: [0, 0]}}}
- {id: blend_13, type: blend, in: {source: input_grayscale_6, destination: uniform_1}, params: {blendingmode: switch, opacitymult: "=ifelse(get_bool('user_metallic'), 1.0, 0.0)", outputsize: {relative_to_parent: [0, 0]}}}
- {id: output_4, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: blend_13}, params: {label: Metallic, group: Material}}
