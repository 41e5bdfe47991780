// SPDX-License-Identifier: GPL-3.0-or-later
#include "AgsColorDefaults.h"

#include "vtkSMSettings.h"

#include <sstream>

namespace
{
/// ColorBrewer's qualitative Set3 (12 pale, distinct colours: edges stay visible on them).
constexpr double Set3[12][3] = { { 0.553, 0.827, 0.780 }, { 1.000, 1.000, 0.702 },
  { 0.745, 0.729, 0.855 }, { 0.984, 0.502, 0.447 }, { 0.502, 0.694, 0.827 },
  { 0.992, 0.706, 0.384 }, { 0.702, 0.871, 0.412 }, { 0.988, 0.804, 0.898 },
  { 0.851, 0.851, 0.851 }, { 0.737, 0.502, 0.741 }, { 0.800, 0.922, 0.773 },
  { 1.000, 0.929, 0.435 } };
/// Indexed lookup colours annotated values only: ids from 0 up to this get Set3 in turn.
constexpr int AnnotatedIds = 256;
}

void AgsRegisterColorDefaults()
{
  std::ostringstream annotations;
  std::ostringstream colors;
  for (int id = 0; id < AnnotatedIds; ++id)
  {
    annotations << (id > 0 ? "," : "") << '"' << id << "\",\"" << id << '"';
    const double* rgb = Set3[id % 12];
    colors << (id > 0 ? "," : "") << rgb[0] << ',' << rgb[1] << ',' << rgb[2];
  }
  std::ostringstream json;
  json << R"({"array_lookup_tables":{"VirtualFaceId":{"PVLookupTable":{)"
       << R"("IndexedLookup":1,"AnnotationsInitialized":1,"Annotations":[)" << annotations.str()
       << R"(],"IndexedColors":[)" << colors.str() << "]}}}}";
  // Priority 0.5: site settings (1.0) and the user's (the highest) still win.
  vtkSMSettings::GetInstance()->AddCollectionFromString(json.str(), 0.5);
}
