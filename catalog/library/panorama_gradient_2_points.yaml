name: panorama_gradient_2_points
kind: library
package: sbs://panorama_gradients.sbs
graph: panorama_gradient_2_points
label: Panorama Gradient 2 Points
category: pattern
doc: A gradient for lat-long panoramas between two directions on the sphere, each given as a point of the panorama.
note: >-
  For lat-long (equirectangular) maps: u is the longitude (the result wraps horizontally), v the
  latitude from the zenith (v = 0) to the nadir (v = 1). Each pixel is a direction d on the
  sphere; with a1, a2 its great-circle angles to the directions of point_1_position and
  point_2_position, the colour is mix(top_color, bottom_color, a1 / (a1 + a2)): top_color at the
  first point, bottom_color at the second, half-way on the great circle bisecting them. With the
  default points at the zenith and the nadir this is the sky-to-ground gradient linear in
  elevation. The corpus instances set no parameter, so every identifier and default here is
  [uncertain] (named after panorama_gradient_linear's top_color / bottom_color). Alpha is 1.
outputs:
  - {name: output, type: color, doc: "The panorama gradient"}
params:
  - {name: top_color, type: float3, default: [1, 1, 1], min: 0, max: 1,
     doc: "Colour at the first point"}
  - {name: bottom_color, type: float3, default: [0, 0, 0], min: 0, max: 1,
     doc: "Colour at the second point"}
  - {name: point_1_position, type: float2, default: [0.5, 0], min: 0, max: 1,
     doc: "First point as lat-long UV (u: longitude, v: 0 zenith to 1 nadir)"}
  - {name: point_2_position, type: float2, default: [0.5, 1], min: 0, max: 1,
     doc: "Second point as lat-long UV (u: longitude, v: 0 zenith to 1 nadir)"}
