name: panorama_gradient_linear
kind: library
package: sbs://panorama_gradients.sbs
graph: panorama_gradient_linear
label: Panorama Gradient Linear
category: pattern
doc: A sky-to-ground gradient for lat-long panoramas, top colour above one latitude, bottom colour below another, linear between.
note: >-
  For lat-long (equirectangular) maps: u is the longitude, v the latitude from the zenith
  (v = 0) to the nadir (v = 1), so the horizon is v = 0.5. The colour is top_color for v below
  the smaller of point_position (x, y), bottom_color beyond the larger, and a linear ramp in v
  between (equal points: a hard horizon). Identifiers are those of the corpus instance
  (top_color, bottom_color, point_position); the defaults, the ramp being linear in v (not in
  elevation sine) and the point order are [uncertain]. Alpha is 1.
outputs:
  - {name: output, type: color, doc: "The panorama gradient"}
params:
  - {name: top_color, type: float3, default: [1, 1, 1], min: 0, max: 1,
     doc: "Colour of the sky side, above the first point"}
  - {name: bottom_color, type: float3, default: [0, 0, 0], min: 0, max: 1,
     doc: "Colour of the ground side, below the second point"}
  - {name: point_position, type: float2, default: [0.4, 0.6], min: 0, max: 1,
     doc: "Latitudes (as v, 0 = zenith, 0.5 = horizon, 1 = nadir) where the ramp starts and ends"}
