"""docs/tutorial.md, run as a newcomer runs it.

Every ```sh block of the tutorial runs, in order, in one fresh directory that
holds only `build` (a link to the build tree) and `scripts`, with bash -e: a
command that fails fails the test. A ```output block is what the sh block
before it prints: each of its lines must be among that block's output lines,
so the numbers quoted in the tutorial are those the commands give today.

The first sh block is the set-up command, the same as README's command 1, which
CI itself runs: it is checked to be identical to README's and not run again
(it would rebuild the tree this test runs from).

    tutorial_test.py TUTORIAL README BUILD_DIR [--figures DIR]

--figures DIR copies the figures the tutorial shows from the run into DIR
(scripts/tutorial-figures.sh: docs/figures/).
"""
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile

# The figures the tutorial shows: its file name in docs/figures/ ← the run's file.
FIGURES = {"tutorial-mean-difference.svg": "results/my-compare/figure-mean_difference.svg"}


def blocks(markdown):
    """The fenced blocks of a Markdown text: (info string, text, line number)."""
    found, fence = [], re.compile(r"^```(\w*)\s*$")
    lines = markdown.split("\n")
    i = 0
    while i < len(lines):
        m = fence.match(lines[i])
        if m:
            start = i
            i += 1
            body = []
            while i < len(lines) and lines[i] != "```":
                body.append(lines[i])
                i += 1
            if i == len(lines):
                sys.exit(f"tutorial: line {start + 1}: a fenced block is not closed")
            found.append((m.group(1), "\n".join(body), start + 1))
        i += 1
    return found


def readme_command_1(readme):
    m = re.search(r"^1\. .*?\n\n +(bash .*?)\n", readme, re.S | re.M)
    if not m:
        sys.exit("tutorial: README has no set-up command 1")
    return m.group(1).strip()


def main():
    args = sys.argv[1:]
    figures = None
    if "--figures" in args:
        k = args.index("--figures")
        figures = pathlib.Path(args[k + 1]).resolve()
        del args[k:k + 2]
    tutorial, readme, build = (pathlib.Path(a).resolve() for a in args)
    found = blocks(tutorial.read_text())
    sh = [b for b in found if b[0] == "sh"]
    if len(sh) < 2:
        sys.exit("tutorial: fewer than two sh blocks")
    if sh[0][1].strip() != readme_command_1(readme.read_text()):
        sys.exit(f"tutorial: line {sh[0][2]}: the set-up command differs from README's command 1")
    source = readme.parent
    with tempfile.TemporaryDirectory(prefix="labrador-tutorial-") as work:
        work = pathlib.Path(work)
        (work / "build").symlink_to(build)
        (work / "scripts").symlink_to(source / "scripts")
        last_output, ran = None, 0
        for info, text, line in found:
            if info == "sh" and (info, text, line) != sh[0]:
                r = subprocess.run(["bash", "-e", "-o", "pipefail", "-c", text], cwd=work,
                                   capture_output=True, text=True, timeout=600)
                if r.returncode != 0:
                    sys.exit(f"tutorial: line {line}: the block exited with {r.returncode}\n"
                             f"--- stdout\n{r.stdout}\n--- stderr\n{r.stderr}")
                last_output, ran = r.stdout.split("\n"), ran + 1
            elif info == "output":
                if last_output is None:
                    sys.exit(f"tutorial: line {line}: an output block with no sh block before it")
                missing = [l for l in text.split("\n") if l.strip() and l not in last_output]
                if missing:
                    sys.exit(f"tutorial: line {line}: the commands no longer print\n  "
                             + "\n  ".join(missing) + "\n--- they print\n" + "\n".join(last_output))
        for name, produced in FIGURES.items():
            if not (work / produced).is_file():
                sys.exit(f"tutorial: the run made no {produced}, shown as figures/{name}")
            if figures:
                shutil.copyfile(work / produced, figures / name)
            if not (tutorial.parent / "figures" / name).is_file():
                sys.exit(f"tutorial: docs/figures/{name} is missing (scripts/tutorial-figures.sh makes it)")
        print(f"tutorial: {ran} blocks ran")


if __name__ == "__main__":
    main()
