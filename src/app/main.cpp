// omokage: videos of a face at any pose and expression, made from a few photos.
#include <malloc.h>

#include <cstdio>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "app/cli_args.h"
#include "app/commands.h"
#include "util/error.h"
#include "util/printable.h"

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define OMOKAGE_ADDRESS_SANITIZER 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(OMOKAGE_ADDRESS_SANITIZER)
// AddressSanitizer's allocator ignores mallopt (main): it is asked to fill all of every
// allocation instead, with the same byte.
extern "C" const char* __asan_default_options() {
  return "max_malloc_fill_size=2147483647:malloc_fill_byte=165";
}
#endif

namespace omokage {
namespace {

struct Command {
  const char* name;
  const char* usage;
  const char* summary;
  int (*run)(const Args&);
};

const Command kCommands[] = {
    {"render", "TIMELINE.yaml [-o OUT.mp4] [--frames A:B]", "render a timeline to an MP4 video",
     RunRender},
    {"join", "PIECE.mp4... -o OUT.mp4", "the pieces of one render, joined without re-encoding",
     RunJoin},
    {"still", "TIMELINE.yaml --time SEC -o OUT.png", "the frame 'render' makes at a time",
     RunStill},
    {"frame", "ACTOR.yaml|DIR POSE [EXPR] -o OUT.png", "one synthesized image", RunFrame},
    {"points", "ACTOR.yaml|DIR POSE [EXPR]", "the synthesized feature points as JSON", RunPoints},
    {"check", "FILE.yaml|DIR", "validate a timeline or an actor; list its photos' directions",
     RunCheck},
    {"cues", "TIMELINE.yaml -o CUES.tsv|CUES.json|CUES.dat",
     "the speech's mouth cues for Rhubarb, Moho or Papagayo users", RunCues},
    {"actor synth", "--out DIR | --truth POSE [EXPR] -o OUT.png", "the built-in synthetic actor",
     RunActorSynth},
    {"actor build", "PHOTOS... -o DIR", "an actor from photos (automatic feature points)",
     RunActorBuild},
    {"actor points", "PHOTO -o PHOTO.pts", "a photo's feature points, as a --sample for its actor",
     RunActorPoints},
    {"actor sheet", "DIR -o SHEET.png", "a review sheet of an actor's photos, points and mesh",
     RunActorSheet},
};

void PrintUsage(std::FILE* out) {
  std::fprintf(out,
               "omokage: videos of a face at any pose and expression, made from a few photos\n\n"
               "usage: omokage COMMAND [ARGS...]   (omokage COMMAND --help for details)\n\n");
  for (const Command& c : kCommands) std::fprintf(out, "  %-13s %s\n", c.name, c.summary);
  std::fprintf(out,
               "\nAn actor is its manifest (ACTOR.yaml) or its folder.\n"
               "POSE is --yaw DEG --pitch DEG [--roll DEG], or --sample SAMPLE.pts\n"
               "EXPR is --expression NAME=W[,NAME=W...] (default: the actor's first expression)\n"
               "Exit status: 0 done, 1 failure while running, 2 bad usage or input.\n");
}

bool IsHelp(const std::string& arg) { return arg == "--help" || arg == "-h" || arg == "help"; }

// `omokage actor` alone or with --help: the actor subcommands.
void PrintActorUsage(std::FILE* out) {
  std::fprintf(out,
               "usage: omokage actor SUBCOMMAND [ARGS...]   (omokage actor SUBCOMMAND "
               "--help for details)\n\n");
  for (const Command& c : kCommands) {
    const std::string name = c.name;
    if (name.rfind("actor ", 0) == 0) {
      std::fprintf(out, "  %-7s %s\n  %-7s omokage %s %s\n", name.substr(6).c_str(), c.summary, "",
                   c.name, c.usage);
    }
  }
}

int Dispatch(const std::vector<std::string>& argv) {
  if (argv.empty() || IsHelp(argv[0])) {
    PrintUsage(argv.empty() ? stderr : stdout);
    return argv.empty() ? 2 : 0;
  }
  if (argv[0] == "actor" && (argv.size() == 1 || IsHelp(argv[1]))) {
    PrintActorUsage(argv.size() == 1 ? stderr : stdout);
    return argv.size() == 1 ? 2 : 0;
  }
  if (argv[0] == "--version") {
    std::printf("omokage 0.1.0\n");
    return 0;
  }
  std::vector<std::string> names;
  for (const Command& c : kCommands) {
    const std::string name = c.name;
    names.push_back(name);
    const bool two_words = name.find(' ') != std::string::npos;
    if (!two_words && argv[0] == name) return c.run(Args(argv.begin() + 1, argv.end()));
    if (two_words && argv.size() >= 2 && argv[0] + " " + argv[1] == name) {
      return c.run(Args(argv.begin() + 2, argv.end()));
    }
  }
  const std::string word = argv[0] == "actor" && argv.size() >= 2 ? "actor " + argv[1] : argv[0];
  throw InputError("unknown command '" + word + "'" + DidYouMeanHint(word, names) +
                   " (see 'omokage --help')");
}

}  // namespace
}  // namespace omokage

namespace omokage {
namespace {

// A command that printed its answer succeeded only if the answer got out: a full disk
// or a bad descriptor behind stdout is a failure (exit 1), not a silent loss.
int CheckedStdout(int status) {
  std::cout.flush();
  const bool lost = !std::cout || std::fflush(stdout) != 0 || std::ferror(stdout);
  if (status == 0 && lost) {
    std::cerr << "omokage: error: cannot write to standard output (disk full or output closed?)\n";
    return 1;
  }
  return status;
}

}  // namespace
}  // namespace omokage

int main(int argc, char** argv) {
  // Memory the allocator hands out is filled with one constant byte: libx264 reads some
  // it has not written (its first frame's coding choices change, not its picture), so
  // a video's bytes would otherwise follow whatever the process did before. With the
  // fill they are the same in a sweep's long-lived workers as alone (docs/sweeps.md#cost).
  mallopt(M_PERTURB, 0x5a);
  try {
    return omokage::CheckedStdout(
        omokage::Dispatch(std::vector<std::string>(argv + 1, argv + argc)));
  } catch (const omokage::InputError& e) {
    std::cerr << "omokage: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    // Not an InputError: a library's message may carry input bytes or several lines.
    std::cerr << "omokage: error: " << omokage::Printable(e.what()) << "\n";
    return 1;
  }
}
