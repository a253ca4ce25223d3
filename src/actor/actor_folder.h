// An actor's folder written all at once: into a temporary folder beside the destination,
// then renamed onto it, so the destination is either as before or complete.
#pragma once

#include <string>
#include <vector>

#include "actor/actor.h"

namespace omokage {

/// InputError unless `dir` can receive an actor: absent, an empty folder, or (with
/// `replace`) a folder that holds only an actor or a refused build's draft. Call it
/// before slow work so that a bad -o fails at once. `how_to_replace` ends the message
/// for a folder that is not empty.
void CheckActorFolder(const std::string& dir, bool replace,
                      const std::string& how_to_replace = "add --force to replace it");

/// InputError when one of `inputs` (files the run reads) lies inside `dir`: replacing
/// the folder would remove it.
void CheckNotInside(const std::string& dir, const std::vector<std::string>& inputs);

/// The file that marks a refused build's draft folder, with the reason inside.
inline constexpr const char* kDraftMarker = "BUILD-REFUSED.txt";
/// The review sheet's name in a draft folder.
inline constexpr const char* kDraftSheet = "review.png";

/// Whether `dir` holds an actor.yaml (or a draft's marker) and nothing but the files an
/// actor folder has (actor.yaml, mesh.tri, .png and .pts files, the marker; no
/// subfolders): one safe to replace.
bool HoldsOnlyAnActor(const std::string& dir);

/// SaveActor into a temporary folder beside `dir`, then the rename. InputError (and
/// nothing at `dir`) for an actor that `check` would refuse: an expression with one
/// view, views from one direction, points that fix no geometry. With `replace`, an
/// existing `dir` is moved aside first and removed once the new one is in place.
void SaveActorFolder(const Actor& actor, const std::string& dir, bool replace);

/// What a refused build found, for correction: the photos, their .pts, the mesh, the
/// review sheet (`sheet`, PNG bytes) and the marker with `reason` — no actor.yaml, so it
/// is not taken for an actor. Written like SaveActorFolder (all or nothing).
void SaveDraftFolder(const Actor& draft, const std::string& sheet, const std::string& reason,
                     const std::string& dir, bool replace);

}  // namespace omokage
