#pragma once
// The murk-track subcommands. Each returns the process exit code.

#include <string>
#include <vector>

#include "murk/client/evaluation/campaign.h"

namespace murk::track {

using Args = std::vector<std::string>;

int offline_command(const Args& args);
int expand_command(const Args& args);
int campaign_command(const Args& args);

#ifdef MURK_HAVE_SERVICE_CLIENT
// Requests every sequence from the server(s), evaluates it and writes the
// report (campaign_service.cpp, with the service client of client/service).
int run_campaign(const evaluation::Campaign& campaign, const std::vector<evaluation::SequenceSpec>& sequences,
                 const Args& options);
#endif

}  // namespace murk::track
