// SPDX-License-Identifier: BSD-3-Clause
/**
 * @brief Counts a VTK object's error, warning and progress events in tests.
 *
 * `auto events = li::testing::Watch(filter);` then `events->Errors`,
 * `events->Warnings`, `events->Progress` (a count; the amounts in
 * `events->ProgressValues`), `events->LastMessage` (the text of the last
 * error or warning) and `events->Messages` (all of them). Observing ErrorEvent also keeps VTK from
 * printing the message, so expected errors stay out of the test log.
 */
#ifndef LocalIllumination_FilterEvents_h
#define LocalIllumination_FilterEvents_h

#include "vtkCommand.h"
#include "vtkObject.h"
#include "vtkSmartPointer.h"

#include <string>
#include <vector>

namespace li
{
namespace testing
{

class EventCounter : public vtkCommand
{
public:
  static EventCounter* New() { return new EventCounter; }
  void Execute(vtkObject*, unsigned long event, void* data) override
  {
    if (event == vtkCommand::ProgressEvent)
    {
      ++this->Progress;
      this->ProgressValues.push_back(data ? *static_cast<double*>(data) : -1.0);
      return;
    }
    (event == vtkCommand::ErrorEvent ? this->Errors : this->Warnings)++;
    this->LastMessage = data ? static_cast<const char*>(data) : "";
    this->Messages += this->LastMessage + "\n";
  }
  int Errors = 0;
  int Warnings = 0;
  int Progress = 0;
  std::vector<double> ProgressValues; ///< the amount of each progress event
  std::string LastMessage;
  std::string Messages; ///< every error and warning, one per line
};

inline vtkSmartPointer<EventCounter> Watch(vtkObject* object)
{
  auto counter = vtkSmartPointer<EventCounter>::New();
  object->AddObserver(vtkCommand::ErrorEvent, counter);
  object->AddObserver(vtkCommand::WarningEvent, counter);
  object->AddObserver(vtkCommand::ProgressEvent, counter);
  return counter;
}

} // namespace testing
} // namespace li

#endif
