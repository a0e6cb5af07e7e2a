#include "experiments/monte_carlo/campaign_executor.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <exception>
#include <mutex>
#include <ostream>
#include <set>
#include <string>
#include <thread>

namespace qsddre::experiments {
namespace {

using Clock = std::chrono::steady_clock;

std::string duration_text(double seconds) {
  if (!(seconds >= 0.0) || seconds > 1e8) return "--";
  const long s = static_cast<long>(seconds + 0.5);
  char buffer[32];
  if (s >= 3600)
    std::snprintf(buffer, sizeof buffer, "%ldh%02ldm", s / 3600, s / 60 % 60);
  else
    std::snprintf(buffer, sizeof buffer, "%ldm%02lds", s / 60, s % 60);
  return buffer;
}

/// The reporter thread: wakes a few times a second, draws when due.
class ProgressReporter {
 public:
  ProgressReporter(const ProgressOptions& options, std::size_t total, const std::atomic<std::size_t>& done)
      : options_(options), total_(total), done_(done), start_(Clock::now()) {
    if (options_.stream) thread_ = std::thread([this] { loop(); });
  }
  ~ProgressReporter() { stop(); }

  void stop() {
    if (!thread_.joinable()) return;
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      stopping_ = true;
    }
    wake_.notify_all();
    thread_.join();
    draw(true);
  }

 private:
  void loop() {
    auto last_line = Clock::now();
    std::unique_lock<std::mutex> lock(mutex_);
    while (!wake_.wait_for(lock, std::chrono::milliseconds(250), [this] { return stopping_; })) {
      if (options_.terminal) {
        draw(false);
      } else if (std::chrono::duration<double>(Clock::now() - last_line).count() >= options_.line_interval_s) {
        draw(false);
        last_line = Clock::now();
      }
    }
  }

  void draw(bool final) {
    const std::size_t done = done_.load();
    const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
    const double rate = elapsed > 0.0 ? static_cast<double>(done) / elapsed : 0.0;
    const double left = rate > 0.0 ? static_cast<double>(total_ - done) / rate : -1.0;
    const std::string stats = stats_text(done, rate, duration_text(elapsed), duration_text(left));
    std::ostream& os = *options_.stream;
    if (options_.terminal) {
      os << "\r" << bar_line(done, stats) << (final ? "\n" : "") << std::flush;
    } else {
      os << "monte_carlo: " << stats << "\n" << std::flush;
    }
  }

  std::string stats_text(std::size_t done, double rate, const std::string& elapsed, const std::string& left) const {
    char stats[160];
    std::snprintf(stats, sizeof stats, "%zu/%zu runs  %.2f runs/s  elapsed %s  left %s", done, total_, rate,
                  elapsed.c_str(), left.c_str());
    return stats;
  }

  /// "[####......] stats", at most terminal_columns - 1 characters (a line
  /// filling the last column would wrap on some terminals and the carriage
  /// return would then redraw only its second half), padded with spaces to
  /// cover a longer previous draw. The bar's width is fixed by the longest
  /// stats a run is likely to show, so it does not jump as the numbers grow.
  std::string bar_line(std::size_t done, const std::string& stats) {
    constexpr std::size_t kMaxBar = 30, kMinBar = 5;
    const std::size_t room = options_.terminal_columns > 1 ? options_.terminal_columns - 1 : 1;
    const std::size_t longest = stats_text(total_, 9999.99, "99h59m", "99h59m").size();
    std::string line;
    if (room >= longest + kMinBar + 3) {
      const std::size_t width = std::min(kMaxBar, room - longest - 3);
      const std::size_t filled = total_ ? width * done / total_ : width;
      line = "[" + std::string(filled, '#') + std::string(width - filled, '.') + "] ";
    }
    line = (line + stats).substr(0, room);
    const std::size_t length = line.size();
    if (length < drawn_) line += std::string(drawn_ - length, ' ');
    drawn_ = length;
    return line;
  }

  ProgressOptions options_;
  std::size_t drawn_ = 0;  ///< length of the last bar drawn
  std::size_t total_;
  const std::atomic<std::size_t>& done_;
  Clock::time_point start_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace

std::vector<WorkItem> shard_items(const Campaign& c, const Shard& shard, const std::vector<RunRecord>& done) {
  std::set<std::pair<long, std::string>> finished;
  for (const auto& r : done) finished.emplace(r.case_index, r.controller);
  std::vector<WorkItem> items;
  for (long i = shard.index; i < c.runs; i += shard.count)
    for (std::size_t k = 0; k < c.controllers.size(); ++k)
      if (finished.count({i, c.controllers[k].label}) == 0) items.push_back({i, k});
  return items;
}

std::vector<RunRecord> execute_campaign(const Campaign& campaign, const std::vector<WorkItem>& items, unsigned threads,
                                        CampaignJournal& journal, const ProgressOptions& progress) {
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> done{0};
  std::atomic<bool> failed{false};
  std::mutex mutex;
  std::exception_ptr error;
  std::vector<RunRecord> records;
  records.reserve(items.size());

  const auto worker = [&] {
    while (!failed.load()) {
      const std::size_t i = next.fetch_add(1);
      if (i >= items.size()) break;
      try {
        RunRecord r = fly_case(campaign, items[i].case_index, items[i].controller);
        journal.append(r);
        const std::lock_guard<std::mutex> lock(mutex);
        records.push_back(std::move(r));
      } catch (...) {
        const std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::current_exception();
        failed = true;
      }
      ++done;
    }
  };
  {
    ProgressReporter reporter(progress, items.size(), done);
    std::vector<std::thread> pool;
    const unsigned count =
        std::max(1u, std::min<unsigned>(threads, static_cast<unsigned>(std::max<std::size_t>(1, items.size()))));
    for (unsigned t = 0; t + 1 < count; ++t) pool.emplace_back(worker);
    worker();  // the calling thread is one of the workers
    for (auto& t : pool) t.join();
    reporter.stop();
  }
  if (error) std::rethrow_exception(error);
  return records;
}

}  // namespace qsddre::experiments
