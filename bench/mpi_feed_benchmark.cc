// Two measurements behind docs/cluster.md, under mpirun:
//
// 1. How many rows per second rank 0 of `trajlab bench --mpi` can take (receive, append to
//    runs.jsonl and flush): the other ranks are a stub that returns stored rows at once
//    (mpi_dispatch.h with the real protocol and writer), rank 0 runs no task itself.
//      mpirun -np R bench/mpi_feed_benchmark --rows-from RUNS.jsonl [--rows N] [--jobs J]
// 2. Building a prepared map once per rank against broadcasting it from rank 0: the time of
//    Pipeline::Prepare of a generated 2000 × 2000 map (100 m at 0.05 m) and of MPI_Bcast of
//    the bytes of its PreparedMap (occupancy, inflated occupancy, distance field), packed
//    into one buffer on rank 0 (unpacking on the others is not counted: a lower bound).
//      mpirun -np R bench/mpi_feed_benchmark --map-size 2000
#include <mpi.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "bench/runner/mpi_dispatch.h"
#include "bench/runner/mpi_world.h"
#include "bench/runner/runs_file.h"
#include "core/home_generator.h"
#include "bench/pipeline/pipeline.h"
#include "core/stopwatch.h"

namespace {

using namespace trajlab;

struct Args {
  std::string rows_from;
  int rows = 20000;
  int jobs = 8;
  int map_size = 0;
};

bool ParseArgs(int argc, char** argv, Args* args) {
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i];
    const std::string value = argv[i + 1];
    if (key == "--rows-from") {
      args->rows_from = value;
    } else if (key == "--rows") {
      args->rows = std::stoi(value);
    } else if (key == "--jobs") {
      args->jobs = std::stoi(value);
    } else if (key == "--map-size") {
      args->map_size = std::stoi(value);
    } else {
      return false;
    }
  }
  return argc % 2 == 1 && (!args->rows_from.empty() || args->map_size > 0);
}

void FeedRate(const Args& args, int rank, int ranks) {
  std::vector<std::string> stored;
  std::ifstream in(args.rows_from);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) stored.push_back(line);
  }
  if (stored.empty()) {
    if (rank == 0) std::fprintf(stderr, "no rows in %s\n", args.rows_from.c_str());
    return;
  }
  std::vector<std::size_t> todo(static_cast<std::size_t>(args.rows));
  for (std::size_t i = 0; i < todo.size(); ++i) todo[i] = i;
  const std::string out = (std::filesystem::temp_directory_path() / "trajlab_feed_runs.jsonl").string();
  RunsWriter writer;
  std::string message;
  if (rank == 0 && !writer.Open(out, /*append=*/false, &message)) {
    std::fprintf(stderr, "%s\n", message.c_str());
    MPI_Abort(MPI_COMM_WORLD, 1);
  }
  double bytes = 0.0;
  MPI_Barrier(MPI_COMM_WORLD);
  const Stopwatch watch;
  DispatchTasks(
      todo, args.jobs, /*root_jobs=*/0,
      [&](int, std::size_t task) { return TaskResult{stored[task % stored.size()], true}; },
      [&](std::size_t, const TaskResult& row, int) {
        writer.AppendLine(row.line);
        bytes += static_cast<double>(row.line.size()) + 1.0;
      });
  const double seconds = watch.Seconds();
  if (rank == 0) {
    std::printf("feed: %d rows from %d stub rank(s) × %d threads in %.3f s: %.0f rows/s at rank 0 "
                "(%.0f bytes per row, %.1f MB/s appended and flushed per row)\n",
                args.rows, ranks - 1, args.jobs, seconds, args.rows / seconds,
                bytes / args.rows, bytes / seconds / 1e6);
    std::filesystem::remove(out);
  }
}

void PrepareOrBroadcast(const Args& args, int rank, int ranks) {
  HomeGeneratorOptions options;
  options.width_m = options.height_m = args.map_size * options.resolution;
  options.rooms_x = options.rooms_y = 6;
  options.obstacle_count = 200;
  options.max_attempts = 200000;
  const HomeGeneratorResult home = GenerateHome(options);
  if (home.status != Status::kSuccess) {
    if (rank == 0) std::fprintf(stderr, "generator: %s\n", home.message.c_str());
    return;
  }
  // The paper's map preparation (unknown = occupied, radius 0.2 m): a default PipelineConfig
  // names no stage types and cannot build a pipeline.
  const Pipeline pipeline =
      Pipeline::FromFile(std::string(TRAJLAB_SOURCE_DIR) + "/configs/paper.yaml");
  MPI_Barrier(MPI_COMM_WORLD);
  Stopwatch watch;
  const PreparedMap prepared = pipeline.Prepare(home.home.map);
  double prepare_s = watch.Seconds();
  MPI_Allreduce(MPI_IN_PLACE, &prepare_s, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);

  const std::size_t cells = prepared.map.cells().size();
  const std::size_t doubles = prepared.field.squared_cells_to_blocked().size() +
                              prepared.field.squared_cells_to_free().size() +
                              prepared.field.signed_distances().size();
  std::vector<char> buffer(2 * cells + doubles * sizeof(double));
  MPI_Barrier(MPI_COMM_WORLD);
  watch.Restart();
  if (rank == 0) {
    char* at = buffer.data();
    std::memcpy(at, prepared.map.cells().data(), cells);
    std::memcpy(at += cells, prepared.inflated.cells().data(), cells);
    at += cells;
    for (const std::vector<double>* v :
         {&prepared.field.squared_cells_to_blocked(), &prepared.field.squared_cells_to_free(),
          &prepared.field.signed_distances()}) {
      std::memcpy(at, v->data(), v->size() * sizeof(double));
      at += v->size() * sizeof(double);
    }
  }
  MPI_Bcast(buffer.data(), static_cast<int>(buffer.size()), MPI_BYTE, 0, MPI_COMM_WORLD);
  double broadcast_s = watch.Seconds();
  MPI_Allreduce(MPI_IN_PLACE, &broadcast_s, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  if (rank == 0) {
    std::printf("map %d × %d on %d rank(s): Prepare %.3f s (slowest rank), broadcast of its "
                "%.1f MB %.3f s (slowest rank, packing included, unpacking not)\n",
                prepared.map.width(), prepared.map.height(), ranks, prepare_s,
                buffer.size() / 1e6, broadcast_s);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const MpiSession session;
  const int rank = MpiWorldRank();
  const int ranks = MpiWorldSize();
  Args args;
  if (!ParseArgs(argc, argv, &args)) {
    if (rank == 0) {
      std::fprintf(stderr, "usage: mpi_feed_benchmark --rows-from RUNS.jsonl [--rows N] "
                           "[--jobs J] | --map-size CELLS\n");
    }
    return 2;
  }
  if (!args.rows_from.empty()) FeedRate(args, rank, ranks);
  if (args.map_size > 0) PrepareOrBroadcast(args, rank, ranks);
  return 0;
}
