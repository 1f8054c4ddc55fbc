// SPDX-License-Identifier: BSD-3-Clause
// The plugin's display defaults in ParaView (GUI, pvpython, pvbatch): when the plugin library is
// loaded, a settings collection of the lowest priority (a user's own settings override it) gives
//  - RidgeValleyLinesRepresentation (the lines' display, RidgeValley.xml) lines 3 pixels wide, and
//  - the colour map of the FeatureType array categorical: 1 "ridge" blue, 2 "valley" red, the
//    legend showing those words.
#include "vtkSMSettings.h"

namespace
{
constexpr const char* DisplayDefaults = R"json({
  "representations": {
    "RidgeValleyLinesRepresentation": { "LineWidth": 3.0 }
  },
  "array_lookup_tables": {
    "FeatureType": {
      "Title": "FeatureType",
      "PVLookupTable": {
        "IndexedLookup": 1,
        "AnnotationsInitialized": 1,
        "Annotations": [ "1", "ridge", "2", "valley" ],
        "IndexedColors": [ 0.23, 0.30, 0.75, 0.71, 0.02, 0.15 ]
      }
    }
  }
})json";

struct RegisterDisplayDefaults
{
  RegisterDisplayDefaults()
  {
    vtkSMSettings::GetInstance()->AddCollectionFromString(DisplayDefaults, 0.0);
  }
};
const RegisterDisplayDefaults Registered;
} // namespace
