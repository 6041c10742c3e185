#include "rcrs_protocol/shared_connection.h"

#include <boost/asio/error.hpp>
#include <boost/asio/post.hpp>
#include <utility>

#include "rcrs_protocol/logging.h"

namespace rcrs {

/// One agent's end of a SharedConnection.
class SharedConnection::Link : public KernelLink, public std::enable_shared_from_this<Link> {
 public:
  Link(std::shared_ptr<SharedConnection> owner, std::string label)
      : owner_(std::move(owner)), label_(std::move(label)) {}
  ~Link() override {
    // An agent dropped without closing: the connection must not route to it any more.
    std::erase_if(owner_->by_request_, [this](const auto& e) { return e.second == this; });
    std::erase_if(owner_->by_agent_, [this](const auto& e) { return e.second == this; });
  }
  Link(const Link&) = delete;
  Link& operator=(const Link&) = delete;

  void set_handlers(LinkHandlers h) override { handlers = std::move(h); }
  void start() override {
    if (started || closed) return;
    started = true;
    owner_->start_link(shared_from_this());
  }
  void send(const Message& message) override {
    if (closed) {
      owner_->log_->debug("{}: send after close ignored", label_);
      return;
    }
    owner_->send_from(*this, message);
  }
  /// The connection writes the step's commands of all its agents together (SharedConnection); a flush of
  /// one agent does not cut the batch short.
  void flush() override {}
  void close() override {
    if (!closed) owner_->close_link(*this);
  }
  bool is_open() const override { return open && !closed; }
  void run_in_context(std::function<void()> work) override { owner_->tcp_->run_in_context(std::move(work)); }

  LinkHandlers handlers;
  std::int32_t acted_time = -1;  // the step of the last action command sent
  bool started = false;
  bool open = false;
  bool closed = false;

 private:
  std::shared_ptr<SharedConnection> owner_;
  std::string label_;
};

std::shared_ptr<SharedConnection> SharedConnection::create(boost::asio::io_context& io, Options options) {
  return std::shared_ptr<SharedConnection>(new SharedConnection(io, std::move(options)));
}

SharedConnection::SharedConnection(boost::asio::io_context& io, Options options)
    : options_(std::move(options)),
      log_(or_null_logger(options_.connection.logger)),
      tcp_(Connection::create(io, options_.connection)),
      batch_timer_(tcp_->executor()) {}

SharedConnection::~SharedConnection() {
  batch_timer_.cancel();
}

std::shared_ptr<KernelLink> SharedConnection::add_link(std::string label) {
  auto link = std::make_shared<Link>(shared_from_this(), std::move(label));
  const std::lock_guard lock(links_mutex_);
  links_.push_back(link);
  ++added_;
  return link;
}

std::vector<std::shared_ptr<SharedConnection::Link>> SharedConnection::live_links() {
  std::vector<std::shared_ptr<Link>> out;
  const std::lock_guard lock(links_mutex_);
  std::erase_if(links_, [](const std::weak_ptr<Link>& w) { return w.expired(); });
  for (const auto& w : links_) {
    if (auto l = w.lock(); l && !l->closed) out.push_back(std::move(l));
  }
  return out;
}

void SharedConnection::start_link(const std::shared_ptr<Link>& link) {
  if (closed_) {
    std::weak_ptr<Link> weak = link;
    tcp_->run_in_context([weak] {
      auto l = weak.lock();
      if (!l || l->closed) return;
      l->closed = true;
      if (l->handlers.on_error) {
        l->handlers.on_error(boost::asio::error::not_connected,
                             "the shared connection to the kernel is closed");
      }
      if (l->handlers.on_close) l->handlers.on_close();
    });
    return;
  }
  if (open_) {
    std::weak_ptr<Link> weak = link;
    tcp_->run_in_context([weak] {
      auto l = weak.lock();
      if (!l || l->closed || l->open) return;
      l->open = true;
      if (l->handlers.on_open) l->handlers.on_open();
    });
    return;
  }
  if (started_) return;  // on_open() opens every link started by then
  started_ = true;
  std::weak_ptr<SharedConnection> weak = shared_from_this();
  LinkHandlers h;
  h.on_open = [weak] {
    if (auto self = weak.lock()) self->on_open();
  };
  h.on_message = [weak](Message m) {
    if (auto self = weak.lock()) self->on_message(std::move(m));
  };
  h.on_error = [weak](boost::system::error_code ec, std::string what) {
    if (auto self = weak.lock()) self->on_error(ec, what);
  };
  h.on_close = [weak] {
    if (auto self = weak.lock()) self->on_close();
  };
  tcp_->set_handlers(std::move(h));
  tcp_->start();
}

void SharedConnection::on_open() {
  open_ = true;
  for (const auto& l : live_links()) {
    if (!l->started || l->open || l->closed) continue;
    l->open = true;
    if (l->handlers.on_open) l->handlers.on_open();
  }
}

void SharedConnection::deliver(Link& link, Message message) {
  if (link.closed || !link.handlers.on_message) return;
  link.handlers.on_message(std::move(message));
}

void SharedConnection::on_message(Message message) {
  const auto unroutable = [&](const char* what, std::int32_t id) {
    ++stats_.unroutable;
    log_->warn("{}: {} for {} {}, which no agent of this connection is waiting for: dropped",
               options_.connection.label, message_name(message), what, id);
  };
  if (const auto* ok = std::get_if<KAConnectOK>(&message)) {
    const auto it = by_request_.find(ok->request_id);
    if (it == by_request_.end()) return unroutable("request id", ok->request_id);
    Link* link = it->second;
    by_agent_[ok->agent_id] = link;
    deliver(*link, std::move(message));
    return;
  }
  if (const auto* err = std::get_if<KAConnectError>(&message)) {
    if (err->request_id != 0) {
      const auto it = by_request_.find(err->request_id);
      if (it == by_request_.end()) return unroutable("request id", err->request_id);
      deliver(*it->second, std::move(message));
      return;
    }
    // Request id 0: a refusal of the connection as a whole, for every agent on it (below).
  } else if (const auto* s = std::get_if<KASense>(&message)) {
    const auto it = by_agent_.find(s->agent_id);
    if (it == by_agent_.end()) return unroutable("agent", s->agent_id);
    deliver(*it->second, std::move(message));
    return;
  }
  // Shutdown and anything else: every agent of the connection hears it.
  for (const auto& l : live_links()) deliver(*l, message);
}

void SharedConnection::on_error(boost::system::error_code ec, const std::string& what) {
  if (ec == boost::system::errc::bad_message && !closed_) {
    // A frame that does not decode names no agent: it is skipped (the stream stays in sync) and every agent
    // of the connection runs on; one that missed its sense misses a step, as when the kernel sends none.
    ++stats_.undecodable;
    log_->warn(
        "{}: a frame the kernel sent does not decode and names no agent of the connection: skipped ({})",
        options_.connection.label, what);
    return;
  }
  for (const auto& l : live_links()) {
    if (l->handlers.on_error) l->handlers.on_error(ec, what);
  }
}

void SharedConnection::on_close() {
  closed_ = true;
  open_ = false;
  held_.clear();
  batch_timer_.cancel();
  for (const auto& l : live_links()) {
    l->closed = true;
    l->open = false;
    if (l->handlers.on_close) l->handlers.on_close();
  }
}

void SharedConnection::close_link(Link& link) {
  link.closed = true;
  link.open = false;
  std::erase_if(by_request_, [&link](const auto& e) { return e.second == &link; });
  std::erase_if(by_agent_, [&link](const auto& e) { return e.second == &link; });
  std::weak_ptr<Link> weak = link.shared_from_this();
  tcp_->run_in_context([weak] {
    auto l = weak.lock();
    if (!l) return;
    LinkHandlers h = std::move(l->handlers);
    l->handlers = {};
    if (h.on_close) h.on_close();
  });
  if (live_links().empty()) {
    tcp_->close();  // the last agent is gone: so is the connection
  } else if (held_time_ >= 0 && all_acted(held_time_)) {
    release(false);  // the others were waiting only for this one
  }
}

bool SharedConnection::all_acted(std::int32_t time) const {
  for (const auto& [agent, link] : by_agent_) {
    if (!link->closed && link->acted_time != time) return false;
  }
  return true;
}

void SharedConnection::send_from(Link& link, const Message& message) {
  const bool handshake =
      std::holds_alternative<AKConnect>(message) || std::holds_alternative<AKAcknowledge>(message);
  if (const auto* c = std::get_if<AKConnect>(&message)) by_request_[c->request_id] = &link;
  if (handshake || options_.batch_wait.count() <= 0) {
    release(false);  // what was held goes first: the order of the stream stays that of the sends
    tcp_->send(message);
    if (handshake) tcp_->flush();
    return;
  }
  const std::int32_t time = time_of(message).value_or(held_time_);
  if (!held_.empty() && time != held_time_) release(false);
  const bool first = held_.empty();
  held_.push_back(encode_frame(message));
  held_time_ = time;
  if (is_action_command(message)) link.acted_time = time;
  if (all_acted(time)) {
    release(false);
  } else if (first) {
    arm_batch_timer();
  }
}

void SharedConnection::release(bool timed_out) {
  ++batch_generation_;  // a pending timer finds the batch gone
  if (held_.empty()) return;
  batch_timer_.cancel();
  ++stats_.writes;
  stats_.frames += held_.size();
  if (timed_out) ++stats_.timed_out;
  for (auto& frame : held_) tcp_->send_frame(std::move(frame));
  held_.clear();
  tcp_->flush();
}

void SharedConnection::arm_batch_timer() {
  const std::uint64_t generation = ++batch_generation_;
  batch_timer_.expires_after(options_.batch_wait);
  std::weak_ptr<SharedConnection> weak = shared_from_this();
  batch_timer_.async_wait([weak, generation](const boost::system::error_code& ec) {
    auto self = weak.lock();
    if (ec || !self || generation != self->batch_generation_) return;
    self->log_->debug("{}: {} command(s) of step {} written after {} ms without the other agents'",
                      self->options_.connection.label, self->held_.size(), self->held_time_,
                      self->options_.batch_wait.count());
    self->release(true);
  });
}

}  // namespace rcrs
