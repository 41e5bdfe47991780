// SPDX-License-Identifier: GPL-3.0-or-later
#include "AgsColorDefaults.h"

#include "vtkSMSettings.h"

#include <sstream>
#include <string>

namespace
{
/// ColorBrewer's qualitative Set3 (12 pale, distinct colours: edges stay visible on them).
constexpr double Set3[12][3] = { { 0.553, 0.827, 0.780 }, { 1.000, 1.000, 0.702 },
  { 0.745, 0.729, 0.855 }, { 0.984, 0.502, 0.447 }, { 0.502, 0.694, 0.827 },
  { 0.992, 0.706, 0.384 }, { 0.702, 0.871, 0.412 }, { 0.988, 0.804, 0.898 },
  { 0.851, 0.851, 0.851 }, { 0.737, 0.502, 0.741 }, { 0.800, 0.922, 0.773 },
  { 1.000, 0.929, 0.435 } };

/// Indexed lookup colours annotated values only. VirtualFaceColor, the stages' default
/// colouring, takes at most 6 values on planar faces (ags::ColorNeighbours): 8 leave a
/// margin and keep the legend short. VirtualFaceId, for a user who colours by it, gets
/// Set3 in turn up to this.
constexpr int ColorValues = 8;
constexpr int AnnotatedIds = 256;

/// A categorical lookup table for `name`: values 0 .. count - 1, Set3 in turn.
std::string CategoricalTable(const char* name, int count)
{
  std::ostringstream annotations;
  std::ostringstream colors;
  for (int value = 0; value < count; ++value)
  {
    annotations << (value > 0 ? "," : "") << '"' << value << "\",\"" << value << '"';
    const double* rgb = Set3[value % 12];
    colors << (value > 0 ? "," : "") << rgb[0] << ',' << rgb[1] << ',' << rgb[2];
  }
  return std::string("\"") + name + R"(":{"PVLookupTable":{"IndexedLookup":1,"AnnotationsInitialized":1,)" +
    R"("Annotations":[)" + annotations.str() + R"(],"IndexedColors":[)" + colors.str() + "]}}";
}
}

void AgsRegisterColorDefaults()
{
  const std::string json = R"({"array_lookup_tables":{)" + CategoricalTable("VirtualFaceColor", ColorValues) + "," +
    CategoricalTable("VirtualFaceId", AnnotatedIds) + "}}";
  // Priority 0.5: site settings (1.0) and the user's (the highest) still win.
  vtkSMSettings::GetInstance()->AddCollectionFromString(json, 0.5);
}
