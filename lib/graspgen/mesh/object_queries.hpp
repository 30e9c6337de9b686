#pragma once
// The search structures of an object model (ObjectModel::queries): the contact point tree over
// the samples, per-vertex curvature, sharp edges and the inside / distance / ray queries. The
// planner's own machinery, kept out of the installed object_model.hpp (a user reads the model's
// mesh and samples; these are reached through ObjectModel's accessors in library code).
#include "graspgen/mesh/contact_point_tree.hpp"
#include "graspgen/mesh/curvature.hpp"
#include "graspgen/mesh/object_model.hpp"
#include "graspgen/mesh/sharp_edges.hpp"
#include "graspgen/mesh/surface_query.hpp"

namespace graspgen {

struct ObjectQueries {
  ContactPointTree tree;     // over ObjectModel::samples[i].p
  VertexCurvature curvature; // per vertex of the mesh
  SharpEdges sharp_edges;    // edges of the mesh
  SurfaceQuery surface;      // inside test and closest points
};

}  // namespace graspgen
