#pragma once
// The subcommands of the `meshinv` tool; each returns the process exit code.
namespace meshinv::cli {

int run_template_command(int argc, char** argv);
int run_render_command(int argc, char** argv);
int run_generate_command(int argc, char** argv);
int run_postprocess_command(int argc, char** argv);
int run_reconstruct_command(int argc, char** argv);
int run_segment_command(int argc, char** argv);
int run_dataset_command(int argc, char** argv);
int run_pseudogt_command(int argc, char** argv);
int run_train_command(int argc, char** argv);
int run_evaluate_command(int argc, char** argv);
// evaluate's subcommands (`usage`: evaluate's usage text): the Appendix C study, compare A/ B/
// and join OUT/ (a sharded run's report).
int run_evaluate_sensitivity(int argc, char** argv, const char* usage);
int run_evaluate_compare(int argc, char** argv, const char* usage);
int run_evaluate_join(int argc, char** argv, const char* usage);
// pseudogt's subcommand join: the set's files from the records of its shards.
int run_pseudogt_join(int argc, char** argv, const char* usage);
// reconstruct's subcommand join: the batch report of a list run as shards.
int run_reconstruct_join(int argc, char** argv, const char* usage);

}  // namespace meshinv::cli
