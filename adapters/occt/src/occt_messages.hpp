// While a file is read: OCCT's messages are collected instead of printed (its default
// printer writes to stdout, which would corrupt `castel eval` output), and its progress
// drives a bar on stderr.
#pragma once

#include <Message_ProgressIndicator.hxx>
#include <Message_Printer.hxx>

#include <map>
#include <string>
#include <vector>

namespace castel::occt::detail {

// Collects what OCCT sends to its default messenger, warnings and worse, by text.
class MessageCollector : public Message_Printer {
 public:
  std::map<std::string, int>& counts() { return counts_; }

 protected:
  void send(const TCollection_AsciiString& text, const Message_Gravity gravity) const override;

 private:
  mutable std::map<std::string, int> counts_;
};

// Installs a MessageCollector as the default messenger's only printer for its lifetime,
// and puts the printers back after.
class CapturedMessages {
 public:
  CapturedMessages();
  ~CapturedMessages();
  CapturedMessages(const CapturedMessages&) = delete;
  CapturedMessages& operator=(const CapturedMessages&) = delete;
  /// "OCCT (3 times): text", most frequent first.
  std::vector<std::string> lines() const;

 private:
  Handle(MessageCollector) collector_;
  std::vector<Handle(Message_Printer)> saved_;
};

// "\r  reading file.stp [#########           ] 45%" on stderr, redrawn at most every percent.
class ProgressBar : public Message_ProgressIndicator {
 public:
  explicit ProgressBar(std::string label) : label_(std::move(label)) {}
  ~ProgressBar() override;

 protected:
  void Show(const Message_ProgressScope& scope, const Standard_Boolean force) override;

 private:
  std::string label_;
  int shown_ = -1;
};

}  // namespace castel::occt::detail
