#pragma once
/// A prediction's text output set (report.txt, results.json, the CSV histories): written by
/// the report layer, declared in shipman/report/output_set.hpp; this header keeps the
/// names available where they were, with the prediction they are written from.

#include "shipman/prediction.hpp"
#include "shipman/report/output_set.hpp"
