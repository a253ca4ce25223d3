// An actor made from photos: feature points found by dlib (or read from .pts files
// beside the photos), the head outline added, the mean shape's mesh, stable points and
// their 3D reference.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "actor/actor.h"
#include "landmarks/landmark_detector.h"

namespace omokage {

/// One photo and the expression it shows.
struct PhotoInput {
  std::string path;
  std::string expression;
};

struct BuildOptions {
  std::string name = "actor";
  std::string model_path = kDefaultShapeModel;
  std::optional<std::string> mesh_file;    ///< a mesh file (actor/mesh_file.h) to use as is
  std::optional<std::vector<int>> stable;  ///< representative points; default by scheme
  /// Keep each photo's traced matte in the actor (ActorView::matte), so that frames cut
  /// the photos' backgrounds out with it. Off by default: where the matte misses part of
  /// the person (a collar the colour of the wall), every frame would miss it too.
  bool keep_mattes = false;
};

/// What the builder did with each photo, and what it warns about.
struct BuildLog {
  std::vector<std::string> lines;  ///< one line per photo: detected or imported
  std::vector<std::string> warnings;
};

/// Builds the actor (photos in memory, ActorView file names set from the photos' names).
/// Rules:
///  - a photo with a .pts of the same stem beside it uses those points; others are
///    detected (the largest face; a warning when there are several);
///  - points in the iBUG 68 scheme (detected, or a .pts of 68 points) get the forehead
///    arc after them (head_outline.h), and then (83 points) the person's outline traced
///    on the photo's matte (person_outline.h); a .pts of 107 points is used as it is, and
///    so is any other count, and then every photo needs such a .pts;
///  - mesh: --mesh as given, else Delaunay on the mean face and a strip from its border
///    to the person's outline (RingStrip), without triangles that are flat in every
///    photo (closed lips); stable: as given, else the nose and eye corners
///    for the iBUG scheme, with the person's own 3D reference fitted to the photos
///    (person_reference.h), or six spread-out points (no reference, and a warning) for
///    another scheme;
///  - a mirrored face is an InputError naming the photo; a shape far from the others is
///    a warning;
///  - every expression needs at least two photos.
/// `draft`, when given, receives the photos, their points and the mesh as soon as they
/// are found, so that a build refused after that can still show them for correction.
Actor BuildActorFromPhotos(const std::vector<PhotoInput>& photos, const BuildOptions& options,
                           BuildLog* log, Actor* draft = nullptr);

}  // namespace omokage
