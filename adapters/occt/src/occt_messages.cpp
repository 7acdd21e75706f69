#include "occt_messages.hpp"

#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Message_ProgressScope.hxx>
#include <TCollection_AsciiString.hxx>

#include <algorithm>
#include <cstdio>
#include <utility>

namespace castel::occt::detail {

void MessageCollector::send(const TCollection_AsciiString& text, const Message_Gravity gravity) const {
  if (gravity < Message_Warning) return;  // trace and info
  // Without the frame of stars and blanks OCCT puts around some messages.
  const std::string s = text.ToCString();
  const auto start = s.find_first_not_of(" *\n\r\t");
  if (start == std::string::npos) return;
  const auto end = s.find_last_not_of(" *\n\r\t");
  ++counts_[s.substr(start, end - start + 1)];
}

CapturedMessages::CapturedMessages() : collector_(new MessageCollector) {
  const Handle(Message_Messenger)& messenger = Message::DefaultMessenger();
  for (Message_SequenceOfPrinters::Iterator it(messenger->Printers()); it.More(); it.Next())
    saved_.push_back(it.Value());
  messenger->ChangePrinters().Clear();
  messenger->AddPrinter(collector_);
}

CapturedMessages::~CapturedMessages() {
  const Handle(Message_Messenger)& messenger = Message::DefaultMessenger();
  messenger->ChangePrinters().Clear();
  for (const auto& p : saved_) messenger->AddPrinter(p);
}

std::vector<std::string> CapturedMessages::lines() const {
  std::vector<std::pair<std::string, int>> all(collector_->counts().begin(), collector_->counts().end());
  std::stable_sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  std::vector<std::string> out;
  for (const auto& [text, n] : all)
    out.push_back(n == 1 ? "OCCT: " + text : "OCCT (" + std::to_string(n) + " times): " + text);
  return out;
}

ProgressBar::~ProgressBar() {
  if (shown_ >= 0) std::fputs("\r\033[K", stderr);  // clear the bar's line
}

void ProgressBar::Show(const Message_ProgressScope&, const Standard_Boolean force) {
  const int percent = static_cast<int>(std::clamp(GetPosition(), 0.0, 1.0) * 100.0);
  if (percent == shown_ && !force) return;
  shown_ = percent;
  const int width = 30, filled = percent * width / 100;
  std::fprintf(stderr, "\r  reading %s [%s%s] %3d%%", label_.c_str(), std::string(static_cast<std::size_t>(filled), '#').c_str(),
               std::string(static_cast<std::size_t>(width - filled), ' ').c_str(), percent);
  std::fflush(stderr);
}

}  // namespace castel::occt::detail
