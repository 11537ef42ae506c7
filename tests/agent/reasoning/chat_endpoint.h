// A chat-completions endpoint on 127.0.0.1 for tests (cpp-httplib): serves
// POST /v1/chat/completions with the given handler on a port of its own,
// until destroyed.
#pragma once

#include <chrono>
#include <functional>
#include <string>
#include <thread>

#include <httplib.h>
#include <nlohmann/json.hpp>

namespace zsn::agent::reasoning::testing {

class ChatEndpoint {
 public:
  using Handler = std::function<void(const httplib::Request&, httplib::Response&)>;
  explicit ChatEndpoint(Handler handler) {
    server_.Post("/v1/chat/completions", std::move(handler));
    port_ = server_.bind_to_any_port("127.0.0.1");
    thread_ = std::thread([this] { server_.listen_after_bind(); });
    while (!server_.is_running()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ~ChatEndpoint() {
    server_.stop();
    thread_.join();
  }
  std::string url() const { return "http://127.0.0.1:" + std::to_string(port_) + "/v1"; }

 private:
  httplib::Server server_;
  std::thread thread_;
  int port_ = 0;
};

// A chat completion whose message is `content`, with token counts.
inline std::string Completion(const std::string& content, int prompt_tokens = 120, int completion_tokens = 30) {
  return nlohmann::json{{"choices", {{{"index", 0}, {"message", {{"role", "assistant"}, {"content", content}}}}}},
                        {"usage", {{"prompt_tokens", prompt_tokens}, {"completion_tokens", completion_tokens}}}}
      .dump();
}

}  // namespace zsn::agent::reasoning::testing
