// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ControllerCommunicator.h
 * @brief Internal helper of vtkSurfaceNormals: a vtkMultiProcessController as
 * the li::Communicator of the core's seam exchange (li/SeamExchange.h). Not
 * installed.
 */
#ifndef LI_VTK_CONTROLLER_COMMUNICATOR_H
#define LI_VTK_CONTROLLER_COMMUNICATOR_H

#include "li/SeamExchange.h"

class vtkMultiProcessController;

namespace li
{
namespace vtk
{
namespace detail
{

/**
 * Messages over a vtkMultiProcessController: a message is its length, then
 * its words (two sends, tags 794150 and 794151); the reductions are the
 * controller's AllReduce.
 */
class ControllerCommunicator : public li::Communicator
{
public:
  explicit ControllerCommunicator(vtkMultiProcessController* controller);
  int Rank() const override;
  int Size() const override;
  void Send(const std::vector<std::uint64_t>& words, int to) override;
  void Receive(std::vector<std::uint64_t>& words, int from) override;
  void AllReduce(Span<std::int64_t> values, Operation operation) override;
  void AllReduce(Span<double> values, Operation operation) override;

private:
  vtkMultiProcessController* Controller;
};

} // namespace detail
} // namespace vtk
} // namespace li

#endif
