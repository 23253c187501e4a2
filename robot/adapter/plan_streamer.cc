#include "robot/adapter/plan_streamer.h"

#include <random>
#include <utility>

#include "clawplan/client/retry_policy.h"

namespace clawplan::adapter {

PlanStreamer::PlanStreamer(ConnectFn connect, PlanStreamerOptions options,
                           PlanStreamerCallbacks callbacks)
    : connect_(std::move(connect)),
      options_(std::move(options)),
      callbacks_(std::move(callbacks)) {}

PlanStreamer::~PlanStreamer() { Stop(); }

void PlanStreamer::Start() {
  std::lock_guard<std::mutex> lock(mu_);
  if (thread_.joinable() || stop_) return;
  thread_ = std::thread([this] { Run(); });
}

void PlanStreamer::Stop() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    stop_ = true;
    cv_.notify_all();
  }
  if (thread_.joinable()) thread_.join();
}

void PlanStreamer::Enqueue(std::uint64_t sequence_id, grasp::v1::AnalyzeRequest request,
                           std::string file) {
  std::lock_guard<std::mutex> lock(mu_);
  pending_[sequence_id] = Pending{std::move(request), std::move(file)};
  cv_.notify_all();
}

std::size_t PlanStreamer::unanswered() const {
  std::lock_guard<std::mutex> lock(mu_);
  return pending_.size();
}

std::uint64_t PlanStreamer::duplicates_dropped() const {
  std::lock_guard<std::mutex> lock(mu_);
  return duplicates_;
}

void PlanStreamer::OnResult(grasp::v1::PatchResult result, int attempt) {
  std::unique_lock<std::mutex> lock(mu_);
  if (stop_) return;  // Stop() is cancelling this stream
  const std::uint64_t id = result.sequence_id();
  auto it = pending_.find(id);
  if (answered_.count(id) || it == pending_.end()) {
    ++duplicates_;
    return;
  }
  const std::string file = std::move(it->second.file);
  pending_.erase(it);
  answered_.insert(id);
  const bool became_up = !link_up_;
  if (became_up) {
    link_up_ = true;
    reported_down_ = false;
  }
  lock.unlock();
  if (became_up && callbacks_.on_link) callbacks_.on_link(true, "answer received", attempt);
  if (callbacks_.on_result) callbacks_.on_result(result, file);
}

void PlanStreamer::SendLoop(client::PlannerClient& client, client::AnalyzeStream& stream) {
  using Clock = std::chrono::steady_clock;
  std::uint64_t last_sent = 0;
  bool sent_any = false;
  auto next_probe = Clock::now() + options_.probe_interval;
  std::unique_lock<std::mutex> lock(mu_);
  auto has_next = [&] {
    return sent_any ? pending_.upper_bound(last_sent) != pending_.end() : !pending_.empty();
  };
  while (true) {
    cv_.wait_until(lock, next_probe, [&] { return stop_ || stream_broken_ || has_next(); });
    if (stop_ || stream_broken_) return;
    if (Clock::now() >= next_probe) {
      lock.unlock();
      Result<bool> health = client.CheckHealth();
      lock.lock();
      next_probe = Clock::now() + options_.probe_interval;
      if (!health.ok() && health.status().code() == StatusCode::kUnavailable) {
        if (down_reason_.empty()) down_reason_ = health.status().ToString();
        stream_broken_ = true;
        return;
      }
      continue;
    }
    if (!has_next()) continue;
    auto it = sent_any ? pending_.upper_bound(last_sent) : pending_.begin();
    const std::uint64_t id = it->first;
    grasp::v1::AnalyzeRequest request = it->second.request;  // a copy: may be resent
    lock.unlock();
    Status s = stream.Send(id, std::move(request));
    lock.lock();
    last_sent = id;
    sent_any = true;
    if (s.code() == StatusCode::kUnavailable) {
      if (down_reason_.empty()) down_reason_ = s.ToString();
      stream_broken_ = true;
      return;
    }
    // Other errors: the patch was refused locally; it cannot be sent.
    if (!s.ok()) {
      auto refused_it = pending_.find(id);
      if (refused_it == pending_.end()) continue;  // answered meanwhile
      grasp::v1::PatchResult refused;
      refused.set_sequence_id(id);
      refused.set_status_code(3);  // INVALID_ARGUMENT
      refused.set_status_message(s.message());
      const std::string file = std::move(refused_it->second.file);
      pending_.erase(refused_it);
      answered_.insert(id);
      lock.unlock();
      if (callbacks_.on_result) callbacks_.on_result(refused, file);
      lock.lock();
    }
  }
}

void PlanStreamer::Run() {
  int attempt = 0;
  int retry = 0;  // failed streams since the last one that answered
  std::minstd_rand random(
      static_cast<unsigned>(std::chrono::steady_clock::now().time_since_epoch().count()));
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  while (true) {
    {
      std::lock_guard<std::mutex> lock(mu_);
      if (stop_) return;
      stream_broken_ = false;
      down_reason_.clear();
    }
    ++attempt;
    std::string reason;
    Result<std::unique_ptr<client::PlannerClient>> connected = connect_();
    if (connected.ok()) {
      std::unique_ptr<client::PlannerClient> client = std::move(connected).value();
      Result<std::unique_ptr<client::AnalyzeStream>> opened = client->OpenStream(
          options_.stream,
          [this, attempt](grasp::v1::PatchResult r) { OnResult(std::move(r), attempt); });
      if (opened.ok()) {
        std::unique_ptr<client::AnalyzeStream> stream = std::move(opened).value();
        SendLoop(*client, *stream);
        // Cancels the call if it is still open and joins the stream's reader
        // (mu_ is not held: the reader may be waiting for it in OnResult).
        stream.reset();
      } else {
        reason = opened.status().ToString();
      }
    } else {
      reason = connected.status().ToString();
    }

    std::unique_lock<std::mutex> lock(mu_);
    if (stop_) return;
    if (down_reason_.empty()) down_reason_ = reason;
    if (link_up_) retry = 0;  // this stream worked
    if (link_up_ || !reported_down_) {
      link_up_ = false;
      reported_down_ = true;
      const std::string why = down_reason_;
      lock.unlock();
      if (callbacks_.on_link) callbacks_.on_link(false, why, attempt);
      lock.lock();
    }
    ++retry;
    const std::chrono::milliseconds delay =
        client::BackoffDelay(retry, options_.backoff, unit(random));
    if (cv_.wait_for(lock, delay, [&] { return stop_; })) return;
  }
}

}  // namespace clawplan::adapter
