#pragma once
// VTK reports failures through error events and its output window rather than return values: this
// collects them from one algorithm so the caller can throw a ps::Error with the message.
#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkNew.h>
#include <vtkObject.h>

#include <string>

#include "core/common/error.h"

namespace ps::io {

class VtkErrorCatcher {
 public:
  explicit VtkErrorCatcher(vtkAlgorithm* algorithm) {
    vtkObject::GlobalWarningDisplayOff();  // our own messages replace VTK's console output
    callback_->SetClientData(this);
    callback_->SetCallback([](vtkObject*, unsigned long, void* self, void* data) {
      auto* me = static_cast<VtkErrorCatcher*>(self);
      if (me->message_.empty() && data) me->message_ = static_cast<const char*>(data);
      me->failed_ = true;
    });
    algorithm->AddObserver(vtkCommand::ErrorEvent, callback_);
  }
  bool failed() const { return failed_; }
  void throw_if_failed(const std::string& path) const {
    if (!failed_) return;
    std::string m = message_;
    // VTK's messages start with "ERROR: In <source file>, line N ... vtkClass: ": keep the last part.
    auto pos = m.rfind("): ");
    if (pos != std::string::npos) m = m.substr(pos + 3);
    while (!m.empty() && (m.back() == '\n' || m.back() == ' ')) m.pop_back();
    throw Error(path + ": cannot be read" + (m.empty() ? std::string() : " (" + m + ")"));
  }

 private:
  vtkNew<vtkCallbackCommand> callback_;
  std::string message_;
  bool failed_ = false;
};

}  // namespace ps::io
