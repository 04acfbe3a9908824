# Sci-fi hex armour: hexagonal armour plates (an alveolus pattern cut into flat plates), every
# plate given its own height and tint by a flood fill, bevelled edges, glowing energy in the
# gaps between plates and scuffed, polished plate rims.
# Exposed parameters: `tiling` (hexagons across), `gap` (gap between plates), `plate_color`,
# `glow_color` (the gap energy colour).
graph: scifi_hex_armor
params:
  tiling: {type: int, default: 6, min: 2, max: 16, widget: slider, label: Tiling}
  gap: {type: float, default: 0.5, min: 0.125, max: 1, widget: slider, label: Gap}
  plate_color: {type: float4, default: [0.3, 0.34, 0.4, 1], widget: color, label: "Plate Color"}
  glow_color: {type: float4, default: [0.1, 0.8, 1, 1], widget: color, label: "Glow Color"}
nodes:
- {id: hexes, type: alveolus, params: {Tiling: "=get_integer1('tiling')"}}
- {id: plate_mask, type: levels, in: {input1: hexes}, params: {levelinlow: "=mul(get_float1('gap'), 0.2)", levelinhigh: "=add(mul(get_float1('gap'), 0.2), 0.03)"}}
- {id: plate_fill, type: flood_fill, in: {mask: plate_mask}}
- {id: plate_random, type: flood_fill_to_random_grayscale, in: {input: plate_fill.output}}
- {id: plate_bevel, type: levels, in: {input1: hexes}, params: {levelinlow: "=mul(get_float1('gap'), 0.2)", levelinhigh: "=add(mul(get_float1('gap'), 0.2), 0.25)"}}
- {id: plate_levels, type: levels, in: {input1: plate_random}, params: {leveloutlow: [0.75, 0.75, 0.75, 0.75]}}
- {id: plates, type: blend, in: {source: plate_levels, destination: plate_bevel}, params: {blendingmode: multiply}}
- {id: scuffs, type: grunge_map_002}
- {id: height_map, type: blend, in: {source: scuffs, destination: plates, opacity: plate_mask}, params: {blendingmode: subtract, opacitymult: 0.03}}
- {id: normal_map, type: normal, in: {input1: height_map}, params: {intensity: 5}}
- {id: rims, type: levels, in: {input1: plate_bevel}, params: {levelinlow: [1, 1, 1, 1], levelinhigh: [0.6, 0.6, 0.6, 0.6]}}
- {id: rim_mask, type: blend, in: {source: plate_mask, destination: rims}, params: {blendingmode: multiply}}
- {id: plate_base, type: uniform, params: {outputcolor: "=get_float4('plate_color')"}}
- {id: plate_tint, type: gradient, in: {input1: plate_random}, params: {gradientrgba: [[0, 0.75], [1, 1.15]]}}
- {id: plate_tinted, type: blend, in: {source: plate_tint, destination: plate_base}, params: {blendingmode: multiply}}
- {id: polished, type: uniform, params: {outputcolor: [0.75, 0.77, 0.8, 1]}}
- {id: with_rims, type: blend, in: {source: polished, destination: plate_tinted, opacity: rim_mask}, params: {opacitymult: 0.6}}
- {id: glow, type: uniform, params: {outputcolor: "=get_float4('glow_color')"}}
- {id: gap_mask, type: invert_grayscale, in: {Source: plate_mask}}
- {id: color_mix, type: blend, in: {source: glow, destination: with_rims, opacity: gap_mask}}
- {id: rough_plates, type: levels, in: {input1: scuffs}, params: {leveloutlow: [0.3, 0.3, 0.3, 0.3], levelouthigh: [0.45, 0.45, 0.45, 0.45]}}
- {id: rough_map, type: blend, in: {source: rim_mask, destination: rough_plates}, params: {blendingmode: subtract, opacitymult: 0.15}}
- {id: metal_map, type: passthrough, in: {input: plate_mask}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: color_mix}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: rough_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal_map}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: height_map}}
