// Rendering a sweep's variations (docs/sweeps.md): each actor is loaded once, by this
// process, and `jobs` worker processes forked from it (which share the loaded actors)
// take the variations one after another from a shared queue, so that one video's start
// and end (speech, the encoder's set-up and flush) overlap another's frames instead of
// leaving cores idle. A video's bytes do not depend on the worker or what it rendered
// before (docs/sweeps.md#cost).
#pragma once

#include <string>
#include <vector>

#include "render/render_video.h"
#include "timeline/sweep.h"

namespace omokage {

/// One variation to render: its video (job's output, kind, encoder, threads; the frame
/// range is the whole variation's) and its data file.
struct SweepItem {
  const Variation* variation = nullptr;
  RenderJob job;
  std::string data;
};

struct SweepRun {
  int jobs = 1;        ///< variations rendered at once
  bool truth = false;  ///< the data files carry the synthetic actor's true points
  bool quiet = false;  ///< no progress on stderr
};

/// Checks every item against its actor (expression and texture names), loading each
/// actor once: InputError before anything is written.
void CheckSweepItems(const std::vector<SweepItem>& items, EngineCache& engines);

/// Renders the items, run.jobs at a time; the first error stops the others (their
/// outputs are not written) and is thrown. Returns 0, or 128 + the signal when
/// SIGINT/SIGTERM arrived (after InstallInterruptHandlers).
int RenderSweep(const std::vector<SweepItem>& items, const SweepRun& run, EngineCache& engines);

}  // namespace omokage
