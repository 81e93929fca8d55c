// SPDX-License-Identifier: MIT
// `shadelab completion bash`: a bash completion script made from the command table, so a new
// command completes without anyone editing a script. A command's options are read from its own
// `--help` when they are completed, so they cannot go stale either; scene arguments complete to
// the built-in scenes' names (`shadelab scenes`) and to files.

#include <cstdio>
#include <string>

#include "app/Commands.h"

namespace shadelab::app {

int completionCommand(const Args& args, const std::vector<std::string>& commands) {
    if (args.size() != 1 || args[0] != "bash") {
        std::fprintf(stderr, "shadelab completion: error: usage: shadelab completion bash "
                             "(only bash is supported)\n");
        return 2;
    }
    std::string words;
    for (const std::string& c : commands) {
        words += c + " ";
    }
    std::printf("# bash completion for shadelab, written by 'shadelab completion bash'\n"
                "_shadelab() {\n"
                "    local cur=${COMP_WORDS[COMP_CWORD]}\n"
                "    if ((COMP_CWORD == 1)); then\n"
                "        COMPREPLY=($(compgen -W '%s--help --version' -- \"$cur\"))\n"
                "        return\n"
                "    fi\n"
                "    local command=${COMP_WORDS[1]}\n"
                "    if [[ $cur == -* ]]; then\n"
                "        local options\n"
                "        options=$(\"${COMP_WORDS[0]}\" \"$command\" --help 2>&1 |\n"
                "                  grep -o -- '--[a-z][a-z0-9-]*' | sort -u)\n"
                "        COMPREPLY=($(compgen -W \"$options\" -- \"$cur\"))\n"
                "        return\n"
                "    fi\n"
                "    local scenes\n"
                "    scenes=$(\"${COMP_WORDS[0]}\" scenes 2>/dev/null | awk '{print $1}')\n"
                "    COMPREPLY=($(compgen -W \"$scenes\" -- \"$cur\") $(compgen -f -- \"$cur\"))\n"
                "}\n"
                "complete -o filenames -F _shadelab shadelab\n",
                words.c_str());
    return 0;
}

} // namespace shadelab::app
