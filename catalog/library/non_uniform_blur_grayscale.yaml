name: non_uniform_blur_grayscale
kind: library
package: sbs://non_uniform_blur_grayscale.sbs
graph: non_uniform_blur_grayscale
label: Non-uniform Blur Grayscale
category: filter
doc: A high-quality blur whose strength varies per pixel with the Effect map (black = sharp, white = full Intensity).
note: >-
  After diffmat's reconstruction (library_nodes.md §3), simplified: Samples passes, each the
  mean of Blades bilinear taps on an ellipse of radius Intensity x Effect (pixels at 256 px)
  around the pixel; each pass blurs the previous result, with the radius decaying
  geometrically to 1/24 of the first over the passes and the blade ring turned by half a blade
  spacing. Anisotropy shrinks the minor axis, Asymmetry pushes the taps to one side along the
  major axis, both turned by Angle (turns). The decay law and the Asymmetry mapping are ours
  [uncertain]. Cost: Samples x Blades taps per pixel. Wraps at the borders.
inputs:
  - {name: Source, type: gray, primary: true, doc: "Image to blur; unconnected reads as black"}
  - {name: Effect, type: gray, doc: "Per-pixel blur amount; unconnected means no blur"}
outputs:
  - {name: Non_Uniform_Blur, type: gray, doc: "The blurred image"}
params:
  - {name: Intensity, type: float, default: 10, min: 0, max: 50, hard_min: 0,
     doc: "Blur radius where Effect is white, in pixels of a 256 px image"}
  - {name: Anisotropy, type: float, default: 0, min: 0, max: 1,
     doc: "Flattens the blur ellipse across Angle (1: a line)"}
  - {name: Asymmetry, type: float, default: 0, min: 0, max: 1,
     doc: "Pushes the blur to one side along Angle (a smear instead of a symmetric blur)"}
  - {name: Angle, type: float, default: 0, min: 0, max: 1,
     doc: "Direction of the ellipse's long axis, in turns"}
  - {name: Samples, type: int, default: 4, min: 1, max: 16, hard_min: 1, hard_max: 64,
     doc: "Number of passes; more gives a smoother blur"}
  - {name: Blades, type: int, default: 5, min: 1, max: 9, hard_min: 1, hard_max: 32,
     doc: "Taps per pass around the ellipse (like aperture blades)"}
versions:
  - id: shared_package
    package: sbs://non_uniform_blur.sbs
    source: >-
      corpus: grondag/Hard-Science-Old@1217ff8e textures/procedural/Bruno_Caustics_Generator.sbs;
      grondag/Hard-Science-Old@1217ff8e textures/procedural/stone.sbs
