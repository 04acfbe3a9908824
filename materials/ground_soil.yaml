# Garden soil: dark crumbly earth of clumps (a rough fractal shaped into lumps), small pebbles and
# bits of straw, damp darker hollows.
# Exposed parameters: `clumps` (size of the soil clumps), `moisture` (darker, less rough damp
# soil), `debris` (pebbles and straw bits).
graph: ground_soil
params:
  clumps: {type: int, default: 8, min: 4, max: 16, widget: slider, label: Clumps}
  moisture: {type: float, default: 0.4, min: 0, max: 1, widget: slider, label: Moisture}
  debris: {type: float, default: 0.4, min: 0, max: 1, widget: slider, label: Debris}
nodes:
- {id: lumps, type: gaussian_noise, params: {scale: "=get_integer1('clumps')"}}
- {id: crumbs, type: bnw_spots_3}
- {id: crumbly, type: blend, in: {source: crumbs, destination: lumps}, params: {blendingmode: overlay, opacitymult: 0.6}}
- {id: pebbles, type: dirt_2, params: {scale: 3}}
- {id: straw, type: fibers_1}
- {id: debris_mask, type: blend, in: {source: straw, destination: pebbles}, params: {blendingmode: max}}
- {id: height_map, type: blend, in: {source: debris_mask, destination: crumbly}, params: {blendingmode: add, opacitymult: "=mul(get_float1('debris'), 0.4)"}}
- {id: soil_col, type: gradient, in: {input1: crumbly}, params: {gradientrgba: [[0, [0.08, 0.05, 0.03]], [0.5, [0.18, 0.12, 0.08]], [1, [0.3, 0.22, 0.15]]]}}
- {id: debris_col, type: uniform, params: {outputcolor: [0.55, 0.48, 0.36, 1]}}
- {id: dry_col, type: blend, in: {source: debris_col, destination: soil_col, opacity: debris_mask}, params: {opacitymult: "=get_float1('debris')"}}
- {id: base_color, type: hsl, in: {input1: dry_col}, params: {luminosity: "=sub(0.5, mul(get_float1('moisture'), 0.12))"}}
- {id: rough_map, type: levels, in: {input1: crumbly}, params: {leveloutlow: "=sub(0.9, mul(get_float1('moisture'), 0.4))", levelouthigh: [0.95, 0.95, 0.95, 0.95]}}
- {id: normal_map, type: normal, in: {input1: height_map}, params: {intensity: 5}}
- {id: metal, type: uniform, params: {colorswitch: false}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: base_color}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: rough_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: height_map}}
