// An actor's folder written all at once: into a temporary folder beside the destination,
// then renamed onto it, so the destination is either as before or complete.
#pragma once

#include <string>

#include "actor/actor.h"

namespace omokage {

/// InputError unless `dir` can receive an actor: absent, an empty folder, or (with
/// `replace`) any folder. Call it before slow work so that a bad -o fails at once.
/// `how_to_replace` ends the message for a folder that is not empty.
void CheckActorFolder(const std::string& dir, bool replace,
                      const std::string& how_to_replace = "add --force to replace it");

/// Whether `dir` holds an actor.yaml and nothing but the files an actor folder has
/// (actor.yaml, mesh.tri, .png and .pts files; no subfolders): one safe to replace.
bool HoldsOnlyAnActor(const std::string& dir);

/// SaveActor into a temporary folder beside `dir`, then the rename. InputError (and
/// nothing at `dir`) for an actor that `check` would refuse: an expression with one
/// view, views from one direction, points that fix no geometry. With `replace`, an
/// existing `dir` is moved aside first and removed once the new one is in place.
void SaveActorFolder(const Actor& actor, const std::string& dir, bool replace);

}  // namespace omokage
