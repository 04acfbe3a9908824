// The one list of node families: each file of src/nodes registers its implementations in its
// register_<file>_nodes function; a test checks that every catalog entry has one and every
// implementation has an entry.
#include "engine/node_registry.h"

namespace mm {

void register_blend_modes_nodes(NodeRegistry& r);
void register_channel_split_merge_nodes(NodeRegistry& r);
void register_filter_blur_nodes(NodeRegistry& r);
void register_filter_edge_nodes(NodeRegistry& r);
void register_filter_flood_fill_nodes(NodeRegistry& r);
void register_filter_height_nodes(NodeRegistry& r);
void register_filter_rt_ao_nodes(NodeRegistry& r);
void register_filter_shape_stroke_nodes(NodeRegistry& r);
void register_fn_processors_nodes(NodeRegistry& r);
void register_fxmap_nodes(NodeRegistry& r);
void register_graph_io_nodes(NodeRegistry& r);
void register_noise_base_nodes(NodeRegistry& r);
void register_noise_cells_nodes(NodeRegistry& r);
void register_noise_composite_nodes(NodeRegistry& r);
void register_noise_directional_nodes(NodeRegistry& r);
void register_noise_fibers_nodes(NodeRegistry& r);
void register_noise_grunge_nodes(NodeRegistry& r);
void register_normal_map_nodes(NodeRegistry& r);
void register_pattern_brick_generator_nodes(NodeRegistry& r);
void register_pattern_geometric_nodes(NodeRegistry& r);
void register_pattern_gradient_linear_nodes(NodeRegistry& r);
void register_pattern_gradient_panorama_nodes(NodeRegistry& r);
void register_pattern_herb_nodes(NodeRegistry& r);
void register_pattern_parquet_nodes(NodeRegistry& r);
void register_pattern_scratches_nodes(NodeRegistry& r);
void register_pattern_shape_nodes(NodeRegistry& r);
void register_pattern_splatter_nodes(NodeRegistry& r);
void register_pattern_splatter_circular_nodes(NodeRegistry& r);
void register_pattern_tile_generator_nodes(NodeRegistry& r);
void register_pattern_tile_generator_color_nodes(NodeRegistry& r);
void register_pattern_tile_random_nodes(NodeRegistry& r);
void register_pattern_tile_sampler_nodes(NodeRegistry& r);
void register_pattern_weave_nodes(NodeRegistry& r);
void register_pixel_adjust_nodes(NodeRegistry& r);
void register_pixel_blend_nodes(NodeRegistry& r);
void register_pixel_filter_local_nodes(NodeRegistry& r);
void register_spatial_bitmap_nodes(NodeRegistry& r);
void register_spatial_blur_nodes(NodeRegistry& r);
void register_spatial_distance_nodes(NodeRegistry& r);
void register_spatial_transform_nodes(NodeRegistry& r);
void register_spatial_warp_nodes(NodeRegistry& r);
void register_text_svg_nodes(NodeRegistry& r);
void register_tone_adjust_nodes(NodeRegistry& r);
void register_tone_color_match_nodes(NodeRegistry& r);
void register_tone_levels_nodes(NodeRegistry& r);
void register_warp_vector_nodes(NodeRegistry& r);
void register_xform_arc_pavement_nodes(NodeRegistry& r);
void register_xform_transform_nodes(NodeRegistry& r);

void register_all_nodes(NodeRegistry& r) {
  register_blend_modes_nodes(r);
  register_channel_split_merge_nodes(r);
  register_filter_blur_nodes(r);
  register_filter_edge_nodes(r);
  register_filter_flood_fill_nodes(r);
  register_filter_height_nodes(r);
  register_filter_rt_ao_nodes(r);
  register_filter_shape_stroke_nodes(r);
  register_fn_processors_nodes(r);
  register_fxmap_nodes(r);
  register_graph_io_nodes(r);
  register_noise_base_nodes(r);
  register_noise_cells_nodes(r);
  register_noise_composite_nodes(r);
  register_noise_directional_nodes(r);
  register_noise_fibers_nodes(r);
  register_noise_grunge_nodes(r);
  register_normal_map_nodes(r);
  register_pattern_brick_generator_nodes(r);
  register_pattern_geometric_nodes(r);
  register_pattern_gradient_linear_nodes(r);
  register_pattern_gradient_panorama_nodes(r);
  register_pattern_herb_nodes(r);
  register_pattern_parquet_nodes(r);
  register_pattern_scratches_nodes(r);
  register_pattern_shape_nodes(r);
  register_pattern_splatter_nodes(r);
  register_pattern_splatter_circular_nodes(r);
  register_pattern_tile_generator_nodes(r);
  register_pattern_tile_generator_color_nodes(r);
  register_pattern_tile_random_nodes(r);
  register_pattern_tile_sampler_nodes(r);
  register_pattern_weave_nodes(r);
  register_pixel_adjust_nodes(r);
  register_pixel_blend_nodes(r);
  register_pixel_filter_local_nodes(r);
  register_spatial_bitmap_nodes(r);
  register_spatial_blur_nodes(r);
  register_spatial_distance_nodes(r);
  register_spatial_transform_nodes(r);
  register_spatial_warp_nodes(r);
  register_text_svg_nodes(r);
  register_tone_adjust_nodes(r);
  register_tone_color_match_nodes(r);
  register_tone_levels_nodes(r);
  register_warp_vector_nodes(r);
  register_xform_arc_pavement_nodes(r);
  register_xform_transform_nodes(r);
}

}  // namespace mm
