// tools/bench --expression-truth [--seed N] [--heads K]: kao's expression library against the
// head model's own truth (kao issue 13's first target). For each of K identities of the model
// (coefficients ~N(0, 1) for every identity mode, from the seed): photograph its neutral mesh as
// kao's users' faces are photographed (tools/photograph's photographer, the landmarks placed by
// the model's correspondence), build the face through kao as `kao build` does (the build never
// sees the coefficients), pose it with each expression of the library as `kao expression apply`
// does, and compare kao's motion of the skin with the model's (motion_truth.h). One JSON
// document on stdout, a table on stderr.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace kao {

struct ExpressionTruthOptions {
    uint64_t seed = 1;
    int heads = 5;
    std::string library = "scenes/expressions/arkit";  // every NAME.json in it, by name
    std::vector<std::string> only;                      // these expressions alone (empty: all)
    std::string keep;                                   // keep the photographs here (else a temporary folder)
    int photo_size = 1024;                              // photo height in pixels (tools/photograph's default)
};

// Returns the exit code (2: bad input, with one message on stderr).
int run_expression_truth(const ExpressionTruthOptions& options);

}  // namespace kao
