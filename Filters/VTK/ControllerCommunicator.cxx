// SPDX-License-Identifier: BSD-3-Clause
#include "ControllerCommunicator.h"

#include "vtkCommunicator.h"
#include "vtkMultiProcessController.h"

#include <algorithm>
#include <vector>

namespace li
{
namespace vtk
{
namespace detail
{
namespace
{
/// Message tags (a length, then the words).
constexpr int kSizeTag = 794150;
constexpr int kDataTag = 794151;
static_assert(sizeof(unsigned long long) == sizeof(std::uint64_t), "64-bit words");
static_assert(sizeof(long long) == sizeof(std::int64_t), "64-bit integers");

int OperationOf(Communicator::Operation operation)
{
  switch (operation)
  {
    case Communicator::Operation::Min:
      return vtkCommunicator::MIN_OP;
    case Communicator::Operation::Max:
      return vtkCommunicator::MAX_OP;
    case Communicator::Operation::Sum:
      break;
  }
  return vtkCommunicator::SUM_OP;
}
} // namespace

ControllerCommunicator::ControllerCommunicator(vtkMultiProcessController* controller)
  : Controller(controller)
{
}

int ControllerCommunicator::Rank() const
{
  return this->Controller->GetLocalProcessId();
}

int ControllerCommunicator::Size() const
{
  return this->Controller->GetNumberOfProcesses();
}

void ControllerCommunicator::Send(const std::vector<std::uint64_t>& words, int to)
{
  const unsigned long long n = words.size();
  this->Controller->Send(&n, 1, to, kSizeTag);
  if (n > 0)
  {
    this->Controller->Send(reinterpret_cast<const unsigned long long*>(words.data()),
      static_cast<vtkIdType>(n),
      to,
      kDataTag);
  }
}

void ControllerCommunicator::Receive(std::vector<std::uint64_t>& words, int from)
{
  unsigned long long n = 0;
  this->Controller->Receive(&n, 1, from, kSizeTag);
  words.assign(static_cast<std::size_t>(n), 0);
  if (n > 0)
  {
    this->Controller->Receive(reinterpret_cast<unsigned long long*>(words.data()),
      static_cast<vtkIdType>(n),
      from,
      kDataTag);
  }
}

void ControllerCommunicator::AllReduce(Span<std::int64_t> values, Operation operation)
{
  std::vector<long long> reduced(values.size(), 0);
  this->Controller->AllReduce(reinterpret_cast<const long long*>(values.data()),
    reduced.data(),
    static_cast<vtkIdType>(values.size()),
    OperationOf(operation));
  std::copy(reduced.begin(), reduced.end(), values.begin());
}

void ControllerCommunicator::AllReduce(Span<double> values, Operation operation)
{
  std::vector<double> reduced(values.size(), 0.0);
  this->Controller->AllReduce(
    values.data(), reduced.data(), static_cast<vtkIdType>(values.size()), OperationOf(operation));
  std::copy(reduced.begin(), reduced.end(), values.begin());
}

} // namespace detail
} // namespace vtk
} // namespace li
