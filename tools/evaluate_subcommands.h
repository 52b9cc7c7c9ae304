#pragma once
// The two subcommands of `meshinv evaluate` beside the evaluation itself: `evaluate sensitivity`
// (the Appendix C study) and `evaluate compare A/ B/`. `usage` is evaluate's usage text.
namespace meshinv::cli {

int run_evaluate_sensitivity(int argc, char** argv, const char* usage);
int run_evaluate_compare(int argc, char** argv, const char* usage);

}  // namespace meshinv::cli
