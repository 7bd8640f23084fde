#pragma once
// From the checker's counterexamples to physical scenarios: for every check
// the chart fails, search the space for a mission that violates a property
// that can show it (verify::checks_explaining) and whose replay through the
// checker's model names that same check. Found or not, each lead is reported.
#include <string>
#include <vector>

#include "falsify/falsify.hpp"

namespace forager::falsify {

struct Lead {
    std::string check;    // the failed check, e.g. "livelock"
    std::string summary;  // its first finding
    std::string property; // the properties searched, "no-stuck,delivers" ("" if none shows the check)
    std::string found;    // the scenario (DIR/PROPERTY/NNN-PROPERTY.toml) that shows it; "" if none
    int violations = 0;   // violations of the property found (any class)
    std::string classes;  // their classes, e.g. "physical, chart-logic (livelock)"
};

// Runs one falsify search per property the leads need, into opt.out/PROPERTY/
// (opt.properties is ignored), and matches the violations to the leads.
std::vector<Lead> search_from_checker(const FalsifyOptions& opt, const std::function<void(const Progress&)>& progress = nullptr);

// The leads' table, also written to opt.out/leads.txt.
std::string format_leads(const std::vector<Lead>& leads);

} // namespace forager::falsify
