#include "allgrasp/solver/DistributedSearch.hpp"

#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <list>
#include <stdexcept>
#include <thread>
#include <vector>

namespace allgrasp {

namespace {

enum Tag : int {
  kStatus = 1,   // rank -> 0: long[4] {idle, queued, processed, acknowledges boxes}
  kGive = 2,     // 0 -> donor: int target rank
  kBoxes = 3,    // donor -> target: boxes, 2 doubles per variable (possibly none)
  kCommand = 4,  // 0 -> rank: int command
  kState = 5,    // rank -> 0: a SearchState as doubles
};

enum Command : int { kSnapshot = 1, kFinish = 2, kStopAndFinish = 3 };

// Messages go out with MPI_Isend (never blocking, so two ranks sending to each other cannot
// deadlock); each buffer lives until its send completes.
class Outbox {
 public:
  template <typename T>
  void send(std::vector<T> data, MPI_Datatype type, int to, int tag) {
    auto& m = pending_.emplace_back();
    m.bytes.resize(data.size() * sizeof(T));
    std::copy_n(reinterpret_cast<const char*>(data.data()), m.bytes.size(), m.bytes.data());
    MPI_Isend(m.bytes.data(), static_cast<int>(data.size()), type, to, tag, MPI_COMM_WORLD,
              &m.request);
  }
  void progress() {
    for (auto it = pending_.begin(); it != pending_.end();) {
      int done = 0;
      MPI_Test(&it->request, &done, MPI_STATUS_IGNORE);
      it = done ? pending_.erase(it) : std::next(it);
    }
  }
  void flush() {
    for (auto& m : pending_) MPI_Wait(&m.request, MPI_STATUS_IGNORE);
    pending_.clear();
  }

 private:
  struct Message {
    std::vector<char> bytes;
    MPI_Request request;
  };
  std::list<Message> pending_;
};

void put_box(std::vector<double>& out, const Box& box) {
  for (const auto& x : box) {
    out.push_back(x.lo());
    out.push_back(x.hi());
  }
}
void put_sized_box(std::vector<double>& out, const Box& box) {
  out.push_back(static_cast<double>(box.size()));
  put_box(out, box);
}

// Reads what put_box wrote; a malformed message is an internal error.
class DoubleReader {
 public:
  explicit DoubleReader(const std::vector<double>& data) : data_(data) {}
  double next() {
    if (at_ >= data_.size()) throw std::runtime_error("truncated message between ranks");
    return data_[at_++];
  }
  long count() { return static_cast<long>(next()); }
  Box box(std::size_t size) {
    std::vector<Interval> intervals;
    for (std::size_t i = 0; i < size; ++i) {
      const double lo = next(), hi = next();
      intervals.emplace_back(lo, hi);
    }
    return Box(std::move(intervals));
  }
  Box sized_box() { return box(static_cast<std::size_t>(count())); }
  bool done() const { return at_ == data_.size(); }

 private:
  const std::vector<double>& data_;
  std::size_t at_ = 0;
};

std::vector<double> encode_boxes(const std::vector<Box>& boxes) {
  std::vector<double> out;
  for (const auto& b : boxes) put_box(out, b);
  return out;
}

std::vector<Box> decode_boxes(const std::vector<double>& data, std::size_t size) {
  if (data.size() % (2 * size) != 0) throw std::runtime_error("malformed boxes between ranks");
  DoubleReader reader(data);
  std::vector<Box> out;
  while (!reader.done()) out.push_back(reader.box(size));
  return out;
}

std::vector<double> encode_state(const SearchState& state) {
  std::vector<double> out;
  out.push_back(static_cast<double>(state.open_boxes.size()));
  for (const auto& b : state.open_boxes) put_box(out, b);
  out.push_back(static_cast<double>(state.certificates.size()));
  for (const auto& c : state.certificates) {
    put_sized_box(out, c.region);
    put_sized_box(out, c.enclosure);
  }
  for (const auto* list : {&state.certified_regions, &state.uncertified}) {
    out.push_back(static_cast<double>(list->size()));
    for (const auto& b : *list) put_sized_box(out, b);
  }
  const auto& s = state.statistics;
  for (double x :
       {double(s.boxes_processed), double(s.boxes_split), double(s.boxes_as_graphs),
        double(s.lp_solved), double(s.lp_pivots), double(s.infeasible_uncertified),
        double(s.bounds_dropped), double(s.peak_open_boxes), s.peak_memory_mb, s.seconds})
    out.push_back(x);
  return out;
}

SearchState decode_state(const std::vector<double>& data, std::size_t size) {
  DoubleReader r(data);
  SearchState state;
  for (long n = r.count(); n > 0; --n) state.open_boxes.push_back(r.box(size));
  for (long n = r.count(); n > 0; --n) {
    Box region = r.sized_box();
    Box enclosure = r.sized_box();
    state.certificates.push_back({std::move(region), std::move(enclosure)});
  }
  for (auto* list : {&state.certified_regions, &state.uncertified})
    for (long n = r.count(); n > 0; --n) list->push_back(r.sized_box());
  auto& s = state.statistics;
  s.boxes_processed = r.count();
  s.boxes_split = r.count();
  s.boxes_as_graphs = r.count();
  s.lp_solved = r.count();
  s.lp_pivots = r.count();
  s.infeasible_uncertified = r.count();
  s.bounds_dropped = r.count();
  s.peak_open_boxes = r.count();
  s.peak_memory_mb = r.next();
  s.seconds = r.next();
  return state;
}

template <typename T>
std::vector<T> receive(const MPI_Status& status, MPI_Datatype type) {
  int count = 0;
  MPI_Get_count(&status, type, &count);
  std::vector<T> data(static_cast<std::size_t>(count));
  MPI_Recv(data.data(), count, type, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
           MPI_STATUS_IGNORE);
  return data;
}

// Half of the queue, at least one box: the donor keeps work for its own workers.
std::vector<Box> donation(Search& search) {
  const long queued = search.queued();
  return search.donate(static_cast<std::size_t>(std::max(1L, queued / 2)));
}

void pause() { std::this_thread::sleep_for(std::chrono::microseconds(500)); }

// A rank other than 0: works, reports its load, gives or takes boxes when told.
void serve(const LiftedSystem& system, const SolverOptions& options) {
  Search search(system, options, true);
  search.start();
  Outbox outbox;
  std::vector<long> reported;
  auto report = [&](bool acknowledge) {
    std::vector<long> status = {search.idle() ? 1L : 0L, search.queued(), search.processed(),
                                acknowledge ? 1L : 0L};
    outbox.send(status, MPI_LONG, 0, kStatus);
    reported = {status[0], status[1], status[2]};
  };
  auto last_report = std::chrono::steady_clock::now();
  for (;;) {
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
    if (flag) {
      if (status.MPI_TAG == kGive) {
        const int target = receive<int>(status, MPI_INT).at(0);
        outbox.send(encode_boxes(donation(search)), MPI_DOUBLE, target, kBoxes);
      } else if (status.MPI_TAG == kBoxes) {
        search.add_open(decode_boxes(receive<double>(status, MPI_DOUBLE), system.size));
        report(true);
      } else if (status.MPI_TAG == kCommand) {
        const int command = receive<int>(status, MPI_INT).at(0);
        if (command != kSnapshot) {
          if (command == kStopAndFinish) search.stop();
          search.close();
          search.join();
        }
        outbox.send(encode_state(search.snapshot()), MPI_DOUBLE, 0, kState);
        if (command != kSnapshot) break;
      } else {
        throw std::runtime_error("unexpected message between ranks");
      }
      continue;
    }
    outbox.progress();
    // Idleness at once (rank 0 waits for it to hand out work), the rest now and then.
    const auto now = std::chrono::steady_clock::now();
    const std::vector<long> current = {search.idle() ? 1L : 0L, search.queued(),
                                       search.processed()};
    if (current[0] != (reported.empty() ? -1 : reported[0]) ||
        (current != reported && now - last_report > std::chrono::milliseconds(20))) {
      report(false);
      last_report = now;
    }
    pause();
  }
  outbox.flush();
}

// Rank 0: works, hands out work, decides the end, merges.
SolveResult coordinate(const LiftedSystem& system, const SolverOptions& options,
                       const SolverOptions& local_options,
                       const std::optional<SearchState>& resumed, int ranks) {
  Search search(system, local_options, true);
  Box initial = initial_search_box(system);  // also the input checks of a resumed search
  if (resumed) {
    search.add_state(*resumed, true);
  } else if (!initial.is_empty()) {
    search.add_open({std::move(initial)});
  }
  // Before any work, while rank 0 holds every box: an unwritable checkpoint is an error at once.
  if (options.output.checkpoint) options.output.checkpoint(search.snapshot());
  search.start();
  const auto start = std::chrono::steady_clock::now();
  const double past_seconds = resumed ? resumed->statistics.seconds : 0;
  auto elapsed = [&] {
    return past_seconds +
           std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  Outbox outbox;
  struct RankView {
    bool idle = false;  // until it says otherwise, a rank may still hold work
    long queued = 0, processed = 0;
    bool incoming = false;  // boxes (possibly none) on the way, not yet acknowledged
  };
  std::vector<RankView> view(static_cast<std::size_t>(ranks));

  auto handle = [&](const MPI_Status& status, std::vector<std::vector<double>>* states) {
    const auto from = static_cast<std::size_t>(status.MPI_SOURCE);
    if (status.MPI_TAG == kStatus) {
      const auto s = receive<long>(status, MPI_LONG);
      view[from].idle = s.at(0) != 0;
      view[from].queued = s.at(1);
      view[from].processed = s.at(2);
      if (s.at(3) != 0) view[from].incoming = false;
    } else if (status.MPI_TAG == kBoxes) {
      search.add_open(decode_boxes(receive<double>(status, MPI_DOUBLE), system.size));
      view[0].incoming = false;
    } else if (status.MPI_TAG == kState && states) {
      (*states)[from] = receive<double>(status, MPI_DOUBLE);
    } else {
      throw std::runtime_error("unexpected message between ranks");
    }
  };
  auto update_own_view = [&] {
    view[0].idle = search.idle();
    view[0].queued = search.queued();
    view[0].processed = search.processed();
  };
  auto transfers_pending = [&] {
    return std::any_of(view.begin(), view.end(), [](const RankView& v) { return v.incoming; });
  };
  // Asks every other rank for its state (sending `command`) and waits for all of them.
  auto gather = [&](int command) {
    std::vector<std::vector<double>> states(static_cast<std::size_t>(ranks));
    std::vector<char> have(static_cast<std::size_t>(ranks), 0);
    for (int r = 1; r < ranks; ++r) outbox.send(std::vector<int>{command}, MPI_INT, r, kCommand);
    int missing = ranks - 1;
    while (missing > 0) {
      int flag = 0;
      MPI_Status status;
      MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
      if (!flag) {
        outbox.progress();
        pause();
        continue;
      }
      const bool state = status.MPI_TAG == kState;
      handle(status, &states);
      if (state && !have[static_cast<std::size_t>(status.MPI_SOURCE)]) {
        have[static_cast<std::size_t>(status.MPI_SOURCE)] = 1;
        --missing;
      }
    }
    std::vector<SearchState> out;
    for (int r = 1; r < ranks; ++r)
      out.push_back(decode_state(states[static_cast<std::size_t>(r)], system.size));
    return out;
  };

  bool stopping = false, snapshot_due = false;
  double last_checkpoint = elapsed();
  const double interval = std::max(0.01, options.output.checkpoint_interval);
  for (;;) {
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
    if (flag) {
      handle(status, nullptr);
      continue;
    }
    outbox.progress();
    update_own_view();
    long processed = 0;  // rank 0's count includes the resumed search's
    for (const auto& v : view) processed += v.processed;
    if (!stopping && ((options.search.max_boxes > 0 && processed >= options.search.max_boxes) ||
                      (options.search.time_limit > 0 && elapsed() > options.search.time_limit) ||
                      (options.search.stop_request && options.search.stop_request->load())))
      stopping = true;
    if (options.output.checkpoint && elapsed() - last_checkpoint >= interval) snapshot_due = true;
    const bool all_idle =
        std::all_of(view.begin(), view.end(), [](const RankView& v) { return v.idle; });
    if (!transfers_pending()) {
      if (all_idle && !stopping) break;
      if (stopping) break;
      if (snapshot_due) {
        // No box on the way: the ranks' states together hold every open box.
        std::vector<SearchState> states = gather(kSnapshot);
        SearchState merged = search.snapshot();
        for (auto& s : states) {
          merged.open_boxes.insert(merged.open_boxes.end(), s.open_boxes.begin(),
                                   s.open_boxes.end());
          merged.certificates.insert(merged.certificates.end(), s.certificates.begin(),
                                     s.certificates.end());
          merged.certified_regions.insert(merged.certified_regions.end(),
                                          s.certified_regions.begin(), s.certified_regions.end());
          merged.uncertified.insert(merged.uncertified.end(), s.uncertified.begin(),
                                    s.uncertified.end());
          auto& m = merged.statistics;
          m.boxes_processed += s.statistics.boxes_processed;
          m.boxes_split += s.statistics.boxes_split;
          m.boxes_as_graphs += s.statistics.boxes_as_graphs;
          m.lp_solved += s.statistics.lp_solved;
          m.lp_pivots += s.statistics.lp_pivots;
          m.infeasible_uncertified += s.statistics.infeasible_uncertified;
          m.bounds_dropped += s.statistics.bounds_dropped;
          m.peak_open_boxes += s.statistics.peak_open_boxes;
          m.peak_memory_mb = std::max(m.peak_memory_mb, s.statistics.peak_memory_mb);
        }
        merged.statistics.seconds = elapsed();
        options.output.checkpoint(merged);
        last_checkpoint = elapsed();
        snapshot_due = false;
        continue;
      }
    }
    // Hand out work: each idle rank without boxes on the way gets some from the most loaded.
    if (!stopping && !snapshot_due)
      for (int target = 0; target < ranks; ++target) {
        auto& t = view[static_cast<std::size_t>(target)];
        if (!t.idle || t.incoming) continue;
        int donor = -1;
        for (int r = 0; r < ranks; ++r)
          if (r != target && view[static_cast<std::size_t>(r)].queued > 0 &&
              (donor < 0 || view[static_cast<std::size_t>(r)].queued >
                                view[static_cast<std::size_t>(donor)].queued))
            donor = r;
        if (donor < 0) break;
        t.incoming = true;
        auto& d = view[static_cast<std::size_t>(donor)];
        d.queued -= std::max(1L, d.queued / 2);  // until it reports again
        if (donor == 0)
          outbox.send(encode_boxes(donation(search)), MPI_DOUBLE, target, kBoxes);
        else
          outbox.send(std::vector<int>{target}, MPI_INT, donor, kGive);
      }
    pause();
  }
  if (stopping) search.stop();
  search.close();
  search.join();
  const std::vector<SearchState> states = gather(stopping ? kStopAndFinish : kFinish);
  outbox.flush();
  for (const auto& s : states) search.add_state(s, false);
  SolveResult result = search.result();
  if (stopping) result.status = SolveStatus::kStopped;
  if (options.output.checkpoint) options.output.checkpoint(search.snapshot());
  return result;
}

}  // namespace

MpiSession::MpiSession(int& argc, char**& argv) {
  // Only under a launcher: a plain run must not depend on MPI's runtime being usable.
  if (!std::getenv("OMPI_COMM_WORLD_SIZE") && !std::getenv("PMIX_RANK") && !std::getenv("PMI_SIZE"))
    return;
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  initialised_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

void MpiSession::abort(int code) const {
  MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);
}

MpiSession::~MpiSession() {
  if (initialised_) MPI_Finalize();
}

SolveResult solve_distributed(const LiftedSystem& system, const SolverOptions& options,
                              const std::optional<SearchState>& resumed) {
  int rank = 0, ranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  // Limits, stop requests and checkpoints are rank 0's decisions over the whole job.
  SolverOptions local = options;
  local.search.max_boxes = 0;
  local.search.time_limit = 0;
  local.search.stop_request = nullptr;
  local.output.checkpoint = nullptr;
  if (rank != 0) {
    local.output.progress = nullptr;
    initial_search_box(system);  // the same input checks on every rank
    serve(system, local);
    return {};
  }
  return coordinate(system, options, local, resumed, ranks);
}

}  // namespace allgrasp
