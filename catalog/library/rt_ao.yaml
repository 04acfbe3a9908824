name: rt_ao
kind: library
package: sbs://rt_ao_v2.sbs
graph: rt_ao
label: Ambient Occlusion (RTAO)
category: filter
doc: Ambient occlusion of a height map by rays shot from every pixel inside a cone around its normal and marched over the height field.
note: >-
  A height-field ray march stands in for Substance's GPU ray tracer. Heights are the input times
  height_scale image widths, or with use_physical_size the input times physical_size.z /
  physical_size.x (the image spans physical_size.x by .y). Each pixel shoots `samples` rays from
  its surface, inside a cone of half-angle spread_angle x 90 degrees around the normal (central
  differences), cosine-weighted or uniform over the cone (the distribution changes the falloff
  toward occluded areas); each ray steps about one pixel at a time (at most 256 steps) over the
  wrapped, bilinearly sampled height field up to max_distance image widths horizontally and is
  occluded when the surface rises above it (rays leaving below the horizon count as occluded).
  The output is the fraction of free rays (1: unoccluded; flat ground stays 1). Directions are a
  stratified set turned by a per-pixel hash, so the result is deterministic and seed-free.
  Identifiers come from the corpus instance and Designer's documentation (height_scale from its
  label); the defaults, the height units and the physical-size convention are [uncertain].
inputs:
  - {name: input, type: gray, primary: true, doc: "Height map"}
outputs:
  - {name: output, type: gray, doc: "Ambient occlusion (1: unoccluded)"}
params:
  - {name: use_physical_size, type: bool, default: false,
     doc: "Takes the height scale from physical_size instead of height_scale"}
  - {name: physical_size, type: float3, default: [100, 100, 3], min: 0, max: 1000,
     doc: "Physical width, length and height depth of the surface (same units); height 1 rises z / x image widths"}
  - {name: height_scale, type: float, default: 0.05, min: 0, max: 1,
     doc: "Height of input value 1, in image widths (without physical size)"}
  - {name: samples, type: int, default: 16, min: 1, max: 256, hard_min: 1, hard_max: 1024,
     doc: "Number of rays per pixel (more: smoother and slower)"}
  - {name: distribution, type: enum, enum: [cosine, uniform], default: cosine,
     doc: "Ray distribution inside the cone: cosine-weighted or uniform (changes the falloff)"}
  - {name: max_distance, type: float, default: 0.1, min: 0, max: 1,
     doc: "Longest horizontal distance (image widths) at which a ray can still be occluded"}
  - {name: spread_angle, type: float, default: 1, min: 0.001, max: 1, hard_min: 0,
     doc: "Cone of the rays around the normal: 1 is the full hemisphere"}
