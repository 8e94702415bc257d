"""Where the repository's parts are, for every module of the toolkit (doc/toolkit.md)."""

import os

POST = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
REPO = os.path.dirname(POST)
EXAMPLES = os.path.join(REPO, "examples")
LAB = os.path.join(EXAMPLES, "lab")
GENESIS = os.path.join(EXAMPLES, "genesis")
CONTACT_MODELS = os.path.join(REPO, "contact_models")
PARAVIEW = os.path.join(POST, "softbond", "paraview")
TOOLKIT = os.path.join(REPO, "bin", "softbond")
DEFAULT_EXE = os.environ.get("SOFTBOND_EXECUTABLE",
                             os.path.join(REPO, "build", "liggghts-softbond"))


def toolkit(*args: str) -> list:
    """The command line of a toolkit subcommand, for running it as a child process."""
    return [TOOLKIT] + list(args)
