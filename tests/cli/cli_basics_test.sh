#!/usr/bin/env bash
# The command line itself: version, help and usage errors.
source "$(dirname "${BASH_SOURCE[0]}")/cli_lib.sh" "$@"

expect version_names_the_program 0 '^p5sim [0-9]+\.[0-9]+\.[0-9]+$' '' -- --version
expect help_lists_the_subcommands 0 'analyze' '' -- --help
expect no_subcommand_is_a_usage_error 2 '' 'subcommand' --
finish
