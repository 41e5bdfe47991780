// SPDX-License-Identifier: GPL-3.0-or-later
// agsvtk::RunReportingErrors, the adapters' error convention (docs/DATA_CONTRACT.md,
// "Errors and warnings"): whatever the work throws, one error message (none for an abort),
// an output emptied of points, cells and arrays, and 1 returned. The bad-input corpus
// (Testing/BadInput) shows the stages keep it; exceptions other than input errors cannot be
// provoked there, so here they are thrown by hand.
#include "AgsTestUtilities.h"
#include "AgsVtkHelpers.h"

#include "vtkConcavityMarker.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"

#include <cstdlib>
#include <functional>
#include <iostream>
#include <new>
#include <stdexcept>
#include <string>
#include <vector>

namespace
{

struct Case
{
  std::string name;
  std::function<void()> work;
  std::string expected; ///< in the one error message; empty: no message at all
};

/// A non-empty output with point, cell and field arrays, as a half-written stage leaves it.
void FillOutput(vtkPolyData* output)
{
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  output->SetPoints(points);
  for (vtkFieldData* data : { static_cast<vtkFieldData*>(output->GetPointData()),
         static_cast<vtkFieldData*>(output->GetCellData()), output->GetFieldData() })
  {
    vtkNew<vtkDoubleArray> stale;
    stale->SetName("VertexKind");
    stale->SetNumberOfValues(7);
    data->AddArray(stale);
  }
}

bool Run(const Case& c)
{
  vtkNew<vtkConcavityMarker> stage;
  vtkNew<agstest::ErrorCounter> errors;
  stage->AddObserver(vtkCommand::ErrorEvent, errors);
  vtkNew<vtkPolyData> output;
  const int result = agsvtk::RunReportingErrors(stage, output, [&] {
    FillOutput(output);
    c.work();
  });
  bool ok = result == 1;
  const std::size_t expectedCount = c.expected.empty() ? 0 : 1;
  if (errors->Errors.size() != expectedCount ||
    (expectedCount == 1 && errors->Errors[0].find(c.expected) == std::string::npos))
  {
    std::cerr << c.name << ": expected " << expectedCount << " error saying \"" << c.expected
              << "\", got " << errors->Errors.size() << "\n";
    ok = false;
  }
  const int arrays = output->GetPointData()->GetNumberOfArrays() +
    output->GetCellData()->GetNumberOfArrays() + output->GetFieldData()->GetNumberOfArrays();
  if (output->GetNumberOfPoints() != 0 || arrays != 0)
  {
    std::cerr << c.name << ": the output keeps " << output->GetNumberOfPoints() << " points and "
              << arrays << " arrays\n";
    ok = false;
  }
  std::cout << (ok ? "ok   " : "FAIL ") << c.name << "\n";
  return ok;
}

} // namespace

int main()
{
  const std::vector<Case> cases{
    { "an input error", [] { throw ags::InputError("loop 3 is open"); }, "loop 3 is open." },
    { "out of memory", [] { throw std::bad_alloc(); }, "out of memory" },
    { "an index out of range", [] { throw std::out_of_range("vector::at"); },
      "internal error (vector::at): please report this input" },
    { "something not an exception", [] { throw 42; }, "internal error of an unknown kind" },
    { "an abort", [] { throw ags::Aborted(); }, "" },
  };
  bool ok = true;
  for (const Case& c : cases)
  {
    ok = Run(c) && ok;
  }
  // Work that throws nothing keeps its output.
  vtkNew<vtkConcavityMarker> stage;
  vtkNew<vtkPolyData> output;
  agsvtk::RunReportingErrors(stage, output, [&] { FillOutput(output); });
  if (output->GetNumberOfPoints() != 1)
  {
    std::cerr << "work that succeeds loses its output\n";
    ok = false;
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
