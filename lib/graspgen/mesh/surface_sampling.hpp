#pragma once
// Uniform surface sampling with step h (paper 3.3), Poisson-disk style:
// 1. candidates: every triangle is split by longest-edge bisection until its longest edge is at
//    most 1.5 h / kCandidateRatio; the centroid of each piece is a candidate. Every surface point
//    then lies within h / kCandidateRatio of a candidate (a centroid is within 2/3 of the longest
//    edge from every point of its piece), and the count follows the area (plus the perimeter).
// 2. greedy elimination in a random order (graspgen::Rng, so a seed fixes the result): a
//    candidate is kept unless a kept sample lies closer than h with a normal less than 120 deg
//    from its own (spatial hash with cells of h). The normal condition keeps the two sides of a
//    wall thinner than h (a cup wall, a plate) from thinning each other out: a fingertip touches
//    one side only.
// Result: no two samples closer than h unless their normals differ by more than 120 deg, and
// every surface point within h (1 + 1/kCandidateRatio) of a sample whose normal is within
// 120 deg of the point's own (a rejected candidate has such a sample within h). Distances are
// Euclidean.
// The normal of a sample is its triangle's face normal (not interpolated): contact normals then
// match what a collision checker sees on the same mesh, and sharp edges stay sharp.
#include <cstdint>
#include <vector>

#include "graspgen/mesh/triangle_mesh.hpp"

namespace graspgen {

struct SurfaceSample {
  Vec3 p = Vec3::Zero();        // position in the object frame
  Vec3 n = Vec3::Zero();        // outward unit face normal of its triangle
  int triangle = -1;            // triangle index in the mesh
  Vec3 bary = Vec3::Zero();     // barycentric weights of the triangle's 3 corners (sum 1)
  double curvature = 0.0;       // normalised mean curvature curv in [0, 1], interpolated (3.6.3)
  double curvature_score = 1.0; // c = 1 - curv
  double sharp_edge_distance = 0.0;  // to the nearest sharp edge, +inf if none (3.6.1)
};

constexpr int kCandidateRatio = 8;
constexpr double kOppositeCos = -0.5;  // cos 120 deg: samples facing further apart never conflict

// samples positions, normals, triangles and barycentric coordinates (the other fields are left at
// their defaults; buildObjectModel fills them); throws Error for step <= 0 or too many samples
std::vector<SurfaceSample> sampleSurface(const TriangleMesh& mesh, double step, std::uint64_t seed);

}  // namespace graspgen
