// SPDX-License-Identifier: MIT
#pragma once

namespace CLI {
class App;
}

namespace fdisim::cli {

/// `fdisim campaign FILE [--jobs N] [--shard i/n] [--db PATH]` and
/// `fdisim campaign merge OUT PART...` (docs/CAMPAIGNS.md). Returns the subcommand;
/// run_campaign_command() runs it once parsed (exit code: 0, 1 failed runs, 2 bad input,
/// 130 interrupted).
CLI::App* add_campaign_command(CLI::App& app);
int run_campaign_command();

/// `fdisim report DB [--out DIR] [--no-plots]`.
CLI::App* add_report_command(CLI::App& app);
int run_report_command();

}  // namespace fdisim::cli
