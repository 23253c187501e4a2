#include "robot/adapter/plan_streamer.h"

#include <algorithm>
#include <chrono>
#include <vector>

#include "clawplan/client/analyze_stream.h"

namespace clawplan::adapter {

PlanStreamer::PlanStreamer(ConnectFn connect, client::StreamOptions stream_options,
                           PlanStreamerCallbacks callbacks)
    : connect_(std::move(connect)),
      stream_options_(stream_options),
      callbacks_(std::move(callbacks)) {}

PlanStreamer::~PlanStreamer() { Stop(); }

void PlanStreamer::Start() {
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

void PlanStreamer::Run() {
  using namespace std::chrono;
  milliseconds backoff{200};
  int attempt = 0;

  while (true) {
    {
      std::unique_lock<std::mutex> lock(mu_);
      if (stop_) return;
      stream_broken_ = false;
      down_reason_.clear();
    }
    ++attempt;
    std::unique_ptr<client::AnalyzeStream> stream;
    if (!client_) {
      Result<std::unique_ptr<client::PlannerClient>> c = connect_();
      if (c.ok())
        client_ = std::move(c).value();
      else
        down_reason_ = c.status().ToString();
    }
    if (client_) {
      Result<std::unique_ptr<client::AnalyzeStream>> opened = client_->OpenStream(stream_options_);
      if (opened.ok())
        stream = std::move(opened).value();
      else
        down_reason_ = opened.status().ToString();
    }
    if (stream) {
      // Reader: results in order; any end of the stream breaks it.
      client::AnalyzeStream* raw = stream.get();
      std::thread reader([this, raw, attempt] {
        while (true) {
          Result<grasp::v1::PatchResult> r = raw->Receive();
          std::unique_lock<std::mutex> lock(mu_);
          if (!r.ok()) {
            down_reason_ = r.status().ToString();
            stream_broken_ = true;
            cv_.notify_all();
            return;
          }
          const std::uint64_t id = r->sequence_id();
          if (answered_.count(id) || !pending_.count(id)) {
            ++duplicates_;
            continue;
          }
          const std::string file = pending_[id].file;
          pending_.erase(id);
          answered_.insert(id);
          if (!link_up_) {
            link_up_ = true;
            reported_down_ = false;
            lock.unlock();
            if (callbacks_.on_link) callbacks_.on_link(true, "answer received", attempt);
            lock.lock();
          }
          lock.unlock();
          if (callbacks_.on_result) callbacks_.on_result(*r, file);
        }
      });

      // Sender: everything unanswered in order, then new patches as they come.
      std::uint64_t last_sent = 0;
      bool sent_any = false;
      while (true) {
        std::unique_lock<std::mutex> lock(mu_);
        cv_.wait(lock, [&] {
          return stop_ || stream_broken_ || pending_.upper_bound(last_sent) != pending_.end() ||
                 (!sent_any && !pending_.empty());
        });
        if (stop_ || stream_broken_) break;
        auto it = sent_any ? pending_.upper_bound(last_sent) : pending_.begin();
        if (it == pending_.end()) continue;
        const std::uint64_t id = it->first;
        grasp::v1::AnalyzeRequest request = it->second.request;  // copy: may be resent
        lock.unlock();
        Status s = raw->Send(id, request);
        lock.lock();
        last_sent = id;
        sent_any = true;
        if (!s.ok() && s.code() == StatusCode::kUnavailable) {
          if (down_reason_.empty()) down_reason_ = s.ToString();  // the reader may say more
          stream_broken_ = true;
          break;
        }
        // Other errors: the patch was refused locally; it cannot be sent.
        if (!s.ok()) {
          grasp::v1::PatchResult refused;
          refused.set_sequence_id(id);
          refused.set_status_code(3);
          refused.set_status_message(s.message());
          const std::string file = pending_[id].file;
          pending_.erase(id);
          answered_.insert(id);
          lock.unlock();
          if (callbacks_.on_result) callbacks_.on_result(refused, file);
        }
      }
      bool stopping;
      {
        std::lock_guard<std::mutex> lock(mu_);
        stopping = stop_;
      }
      if (stopping) {
        // The reader may still be blocked in Receive(); the stream has no
        // cancel call that is safe alongside it. Stop() happens at exit:
        // leave both to the process's end.
        reader.detach();
        (void)stream.release();
        (void)client_.release();
        return;
      }
      // Broken: the reader saw the end, or a write failed (then the read
      // ends too). Join it before the stream goes.
      reader.join();
      stream.reset();
    }
    client_.reset();  // a fresh channel for the next attempt
    {
      std::lock_guard<std::mutex> lock(mu_);
      if (link_up_) backoff = milliseconds(200);  // this stream worked
      if (link_up_ || !reported_down_) {
        link_up_ = false;
        reported_down_ = true;
        if (callbacks_.on_link) callbacks_.on_link(false, down_reason_, attempt);
      }
    }
    std::unique_lock<std::mutex> lock(mu_);
    if (cv_.wait_for(lock, backoff, [&] { return stop_; })) return;
    backoff = std::min(backoff * 2, milliseconds(5000));
  }
}

}  // namespace clawplan::adapter
