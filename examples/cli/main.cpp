// graspdb: the command-line front end of the toolkit (README.md, "The graspdb CLI"). Exit
// status 0 on success, 2 on bad usage, 1 on bad input, with a one-line reason on stderr;
// `graspdb SUBCOMMAND --help` prints a subcommand's usage on stdout.

#include <algorithm>
#include <cstdio>
#include <exception>
#include <iterator>
#include <string>
#include <string_view>
#include <vector>

#include "arguments.hpp"
#include "commands.hpp"

namespace {

/// One subcommand: its usage line (after "graspdb "), printed by `--help` and after every usage
/// error, and what it does, printed by `--help`.
struct Subcommand {
  std::string_view name;
  std::string_view usage;
  std::string_view summary;
  int (*run)(const graspdb::cli::Words&);
};

/// The subcommands that grasp a mesh, whose `--help` also says how sizes are checked.
constexpr std::string_view grasping_subcommands[] = {"grasp", "eigengrasp", "plan"};
constexpr std::string_view mesh_size_note =
    "MESH is read in metres; --scale S multiplies it about its centre of mass (0.001 for a mesh "
    "in millimetres). A mesh far outside what the hand can hold is refused at once, naming the "
    "--scale that fits; --any-size plans anyway (with a warning).";

constexpr Subcommand subcommands[] = {
    {"demo",
     "demo [--data DIR] [--out DIR] [--hands H1,H2,...] [--scales S1,S2,...] [--grasps N] "
     "[--eigengrasp-seconds S] [--threads N] [--json]",
     "The main job on the bundled data: a small labelled object set, its grasp database for "
     "the hands at the four scales (OUT/demo.db, OUT defaults to ./graspdb-demo), a held-out "
     "mug planned from it with each hand, and the leave-one-out experiment's plot.",
     graspdb::cli::run_demo},
    {"massprops", "massprops MESH [--scale S] [--json]",
     "Volume, area, centre of mass, approximate and max radius, principal axes and moments, "
     "counts and watertightness of a mesh.",
     graspdb::cli::run_massprops},
    {"quality",
     "quality CONTACTS.csv [--contact point|soft] [--edges N] [--center x,y,z] [--radius R] "
     "[--json]",
     "Epsilon, volume, form closure and wrench count of the contacts in a CSV file with the "
     "header px,py,pz,nx,ny,nz,mu (inward normals).",
     graspdb::cli::run_quality},
    {"hand", "hand H [--eigen a1,a2] [--json]",
     "The DOFs, joint values, link poses (palm frame) and fingertip positions of hand H at an "
     "eigengrasp amplitude vector (default: the eigengrasp origin).",
     graspdb::cli::run_hand},
    {"hand-policy",
     "hand-policy HAND.urdf --name NAME [--config HAND.json] [--package NAME=DIR,...] "
     "--out HEADER.hpp [--depfile FILE]",
     "Writes the C++ header of a hand policy for the URDF hand (struct named after NAME, e.g. "
     "franka-hand -> FrankaHand): its DOFs, joints, links and shapes as constexpr tables, with "
     "what the URDF leaves open (palm, approach, friction, contact links, eigengrasps, closing "
     "directions) from HAND.json or derived from the geometry. CMake's graspdb_add_hand runs it.",
     graspdb::cli::run_hand_policy},
    {"grasp",
     "grasp MESH --hand H --pose x,y,z,qw,qx,qy,qz [--eigen a1,a2] [--approach D] [--scale S] "
     "[--any-size] [--json]",
     "Places hand H's approach frame at the pose (object frame, metres, w x y z quaternion), "
     "approaches up to D metres until contact and autograsps: final DOFs, contacts, epsilon, "
     "volume, form closure.",
     graspdb::cli::run_grasp},
    {"eigengrasp",
     "eigengrasp MESH --hand H [--grasps N] [--time-limit S] [--seed N] [--threads N] "
     "[--no-polish] [--scale S] [--child-quality epsilon|graspit] [--any-size] [--json]",
     "Runs the eigengrasp planner until N form-closure grasps (default 15) or S seconds "
     "(default 1200): each grasp's pre-grasp, grasp, contacts, epsilon and volume.",
     graspdb::cli::run_eigengrasp},
    {"generate", "generate --out DIR [--count N] [--seed N] [--json]",
     "Writes the procedural labelled object set: OFF meshes in metres, the PSB-style class "
     "file generated.cla and models.csv.",
     graspdb::cli::run_generate},
    {"descriptor", "descriptor MESH [--resolution N] [--order N] [--json]",
     "The 3D Zernike descriptor of a mesh (121 values at order 20).", graspdb::cli::run_descriptor},
    {"stats", "stats --db FILE [--json]",
     "A database's models, scaled models, hands and grasps per hand (the paper's Table I), "
     "jobs done and pending, each hand's recorded digest (marked when this graspdb does not "
     "know the hand or its hand changed); exit 1 with a warning when SQLite finds the file damaged.",
     graspdb::cli::run_stats},
    {"check", "check --db FILE [--json]",
     "Checks a database against everything it promises: SQLite's integrity check, the schema, "
     "every row and build job invariant, and each done job's content digest, so a changed "
     "stored value is found and its job named. Exit 0 when sound, 1 listing each problem.",
     graspdb::cli::run_check},
    {"export", "export --db FILE --out DIR [--json]",
     "Writes a database as CGDB flat text, one file per table (millimetres, w x y z).",
     graspdb::cli::run_export},
    {"import", "import DIR --db FILE [--json]",
     "Reads CGDB flat text into a new, empty database.", graspdb::cli::run_import},
    {"export-grasps",
     "export-grasps INPUT --format moveit|obj|ply --out DIR [--mesh FILE] [--frame ID] "
     "[--hand-frame ID] [--touch ID1,ID2,...] [--approach D] [--json]",
     "Exports the grasps of a result that graspdb eigengrasp, plan or grasp wrote with --json: "
     "moveit writes DIR/grasps.yaml (one moveit_msgs/Grasp YAML document per grasp, poses in "
     "frame ID, default object, metres) and DIR/grasps.json (the same messages); obj and ply "
     "write one mesh per grasp, the object (the result's mesh, or --mesh FILE, at its scale) "
     "with the hand posed at the grasp, metres, object frame.",
     graspdb::cli::run_export_grasps},
    {"view",
     "view INPUT --out PAGE.html [--mesh FILE] [--json] | view --db FILE [--model NAME] [--hand H] "
     "--out PAGE.html [--json]",
     "Writes one self-contained HTML page (three.js inside, opens from disk, no network) showing "
     "the object, the hand at each grasp with its pre-grasp as a ghost, the contacts with inward "
     "normals and friction cones, and a table of the grasps by epsilon; INPUT is a result that "
     "graspdb eigengrasp, plan or grasp wrote with --json, or --db shows a database (every model, "
     "scale and hand, or the model and hand named).",
     graspdb::cli::run_view},
    {"render",
     "render INPUT --out DIR [--grasps N] [--size WxH] [--mesh FILE] [--json] | render --db FILE "
     "[--model NAME] [--hand H] --out DIR [--grasps N] [--size WxH] [--json]",
     "Writes DIR/grasp_000.png, ... : pictures of the first N grasps (default 4) of the page graspdb "
     "view writes for the same input, drawn by headless Chromium at W x H pixels (default 800x600) "
     "with the panels hidden. Chromium is the GRASPDB_CHROMIUM environment variable, else "
     "chromium, chromium-browser or google-chrome on PATH.",
     graspdb::cli::run_render},
    {"merge", "merge SHARD... --db FILE [--json]",
     "Combines shard databases into one, refusing conflicting rows.", graspdb::cli::run_merge},
    {"build",
     "build --models DIR --db FILE [--hands H1,H2,...] [--scales 0.75,1,1.25,1.5] [--grasps 15] "
     "[--time-limit S] [--threads N] [--seed N] [--shard I/N] [--json]",
     "Builds or resumes the grasp database of the models in DIR; every model is first rescaled "
     "to graspable size (an approximate radius of 3 to 8 cm), so any unit works.",
     graspdb::cli::run_build},
    {"plan",
     "plan MESH --db FILE --hand H [--k 5] [--neighbours zernike|class|unordered] [--class C] "
     "[--tau T] [--threads N] [--seed N] [--alignment pca|all|icp] [--max-grasps 15] [--scale S] "
     "[--any-size] [--json]",
     "Database-backed planning: the grasps stored for the mesh's k nearest neighbours, moved "
     "onto it and closed again, best epsilon first. A MESH that is a model of the database is "
     "planned for at its graspable size; --alignment also takes the names the JSON reports "
     "(pca_all_candidates, pca+icp).",
     graspdb::cli::run_plan},
    {"experiment",
     "experiment --db FILE --hand H --out DIR [--k 5] [--models N] [--eigengrasp-seconds S] "
     "[--ranks 15] [--seed N] [--threads N] [--alignment pca|all|icp] [--json]",
     "The leave-one-out experiment over a database: the n-th best grasp's mean epsilon per "
     "method as CSV files and an SVG plot in DIR.",
     graspdb::cli::run_experiment},
};

void print_usage(std::FILE* stream) {
  std::fprintf(stream, "usage: graspdb SUBCOMMAND [ARGS] [--json]\n\nsubcommands:\n");
  for (const Subcommand& s : subcommands) {
    std::fprintf(stream, "  graspdb %.*s\n", static_cast<int>(s.usage.size()), s.usage.data());
  }
  std::fprintf(stream, "\n`graspdb SUBCOMMAND --help` says what a subcommand does.\n");
}

/// `graspdb S --help`: the usage line and what the subcommand does, on stdout.
int print_help(const Subcommand& s) {
  std::printf("usage: graspdb %.*s\n\n%.*s\n", static_cast<int>(s.usage.size()), s.usage.data(),
              static_cast<int>(s.summary.size()), s.summary.data());
  if (std::find(std::begin(grasping_subcommands), std::end(grasping_subcommands), s.name) !=
      std::end(grasping_subcommands)) {
    std::printf("%.*s\n", static_cast<int>(mesh_size_note.size()), mesh_size_note.data());
  }
  return 0;
}

bool asks_for_help(const graspdb::cli::Words& words) {
  return std::any_of(words.begin(), words.end(),
                     [](const std::string& w) { return w == "-h" || w == "--help"; });
}

const Subcommand* find_subcommand(std::string_view name) {
  for (const Subcommand& s : subcommands) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

int unknown_subcommand(std::string_view name) {
  std::fprintf(stderr, "graspdb: unknown subcommand '%.*s'\n", static_cast<int>(name.size()),
               name.data());
  print_usage(stderr);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    print_usage(stderr);
    return 2;
  }
  const std::string_view name = argv[1];
  const graspdb::cli::Words words(argv + 2, argv + argc);
  if (name == "--help" || name == "-h" || name == "help") {
    if (words.empty()) {
      print_usage(stdout);
      return 0;
    }
    const Subcommand* s = find_subcommand(words.front());
    return s ? print_help(*s) : unknown_subcommand(words.front());
  }
  const Subcommand* s = find_subcommand(name);
  if (!s) return unknown_subcommand(name);
  if (asks_for_help(words)) return print_help(*s);
  try {
    return s->run(words);
  } catch (const graspdb::cli::UsageError& e) {
    std::fprintf(stderr, "graspdb %s: %s\nusage: graspdb %.*s\n", argv[1], e.what(),
                 static_cast<int>(s->usage.size()), s->usage.data());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "graspdb %s: %s\n", argv[1], e.what());
    return 1;
  }
}
