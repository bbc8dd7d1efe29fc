#pragma once
// Lines typed on standard input, read by a thread of their own so the window stays live.
#include <deque>
#include <iostream>
#include <mutex>
#include <string>
#include <thread>

namespace adl::window {

class ConsoleInput {
 public:
  ConsoleInput() {
    std::thread([this] {
      std::string line;
      while (std::getline(std::cin, line)) {
        std::lock_guard<std::mutex> lock(mutex_);
        lines_.push_back(line);
      }
    }).detach();  // blocks in getline while the terminal is open; ends with the process
  }
  bool next(std::string& line) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (lines_.empty()) return false;
    line = lines_.front();
    lines_.pop_front();
    return true;
  }

 private:
  std::mutex mutex_;
  std::deque<std::string> lines_;
};

}  // namespace adl::window
