#!/usr/bin/env python3
"""Writes the API of ROS#'s message classes (names and types only) as a TSV file.

Reads the message class sources of a ROS# checkout (siemens/ros-sharp), either a folder or a bare git
repository at a commit, and writes one row per class:

    dialect  namespace  class  ros_message_name  fields  constants  constructors  path

fields:    name:type pairs in declaration order, ';'-separated, those of the base class first (the
           action wrappers inherit theirs from ROS#'s ActionGoal/ActionResult/ActionFeedback/Action,
           whose type parameters are replaced by the wrapper's arguments).
constants: name:type pairs, ';'-separated, RosMessageName left out.
constructors: each public constructor's parameter types in order, in parentheses, ';'-separated
           (the parameterless one is "()"); the class's own, not its base's, as C# does not inherit them.

Types are normalised: C# keywords (float, not Single), T[] for arrays, every message type by its full
name (resolved through the file's namespace and usings against the classes of the same dialect).
Nothing of ROS#'s code is kept: only the names and types that users of its classes compile against
(no constructor bodies, no parameter names).

    python3 extract-message-classes.py --git /path/to/ros-sharp/.git --commit master \
        > message-classes.tsv
"""

import argparse
import os
import re
import subprocess
import sys

MESSAGE_TYPES = "Libraries/RosBridgeClient/MessageTypes"
BASE_MESSAGES = "Libraries/RosBridgeClient/BaseMessages/Actions"
WRAPPER_BASES = ("Action", "ActionGoal", "ActionResult", "ActionFeedback")

KEYWORDS = {
    "Boolean": "bool", "SByte": "sbyte", "Byte": "byte", "Int16": "short", "UInt16": "ushort",
    "Int32": "int", "UInt32": "uint", "Int64": "long", "UInt64": "ulong", "Single": "float",
    "Double": "double", "String": "string", "Char": "char",
}
PRIMITIVES = set(KEYWORDS.values())

PROPERTY = re.compile(r"^\s*public\s+(?!const\b|class\b|static\b|abstract\b)([\w.<>\[\], ]+?)\s+@?(\w+)\s*(\{|;|=|$)")
CONSTANT = re.compile(r"^\s*public\s+const\s+([\w.]+)\s+@?(\w+)\s*=")
CLASS = re.compile(r"^\s*public\s+(?:abstract\s+)?class\s+(\w+)(<[^>]*>)?\s*(?::\s*(\w+)\s*(<.*>)?)?")
NAMESPACE = re.compile(r"^\s*namespace\s+([\w.]+)")
USING = re.compile(r"^\s*using\s+([\w.]+)\s*;")
CONSTRUCTOR = re.compile(r"^\s*public\s+(\w+)\s*\(([^)]*)\)")
ROS_MESSAGE_NAME = re.compile(r'RosMessageName\s*=\s*"([^"]*)"')


class Source:
    """The files of a ROS# checkout: a folder, or a bare git repository at a commit."""

    def __init__(self, folder=None, git=None, commit=None):
        self.folder, self.git, self.commit = folder, git, commit

    def files(self, under):
        if self.folder:
            root = os.path.join(self.folder, under)
            for directory, _, names in os.walk(root):
                for name in names:
                    yield os.path.relpath(os.path.join(directory, name), self.folder).replace(os.sep, "/")
        else:
            out = subprocess.check_output(["git", "-C", self.git, "ls-tree", "-r", "--name-only", self.commit, under], text=True)
            yield from out.splitlines()

    def read(self, path):
        if self.folder:
            with open(os.path.join(self.folder, path), encoding="utf-8-sig") as f:
                return f.read()
        data = subprocess.check_output(["git", "-C", self.git, "show", f"{self.commit}:{path}"])
        return data.decode("utf-8-sig")

    def revision(self):
        if self.folder:
            return "folder " + self.folder
        return subprocess.check_output(["git", "-C", self.git, "rev-parse", self.commit], text=True).strip()


def active_lines(text, ros2):
    """The lines the compiler sees with the ROS2 symbol defined or not (#if ROS2 / #if !ROS2 / #else)."""
    stack = []
    for line in text.splitlines():
        stripped = line.strip()
        m = re.match(r"#if\s+(!?)ROS2\b", stripped)
        if m:
            stack.append(ros2 != (m.group(1) == "!"))
            continue
        if stripped.startswith("#else"):
            stack[-1] = not stack[-1]
            continue
        if stripped.startswith("#endif"):
            stack.pop()
            continue
        if all(stack):
            yield re.sub(r"//.*", "", line)


def parse(text, ros2):
    """Namespace, usings and classes (name, type parameters, base, base arguments, fields, constants, RosMessageName)."""
    namespace, usings, classes = None, [], []
    current = None
    for line in active_lines(text, ros2):
        if m := NAMESPACE.match(line):
            namespace = m.group(1)
        elif m := USING.match(line):
            usings.append(m.group(1))
        elif m := CLASS.match(line):
            params = [p.strip() for p in m.group(2)[1:-1].split(",")] if m.group(2) else []
            args = [a.strip() for a in m.group(4)[1:-1].split(",")] if m.group(4) else []
            current = {"name": m.group(1), "params": params, "base": m.group(3), "args": args,
                       "fields": [], "constants": [], "constructors": [], "ros": None}
            classes.append(current)
        elif current is None:
            continue
        elif m := CONSTANT.match(line):
            if m.group(2) == "RosMessageName":
                current["ros"] = ROS_MESSAGE_NAME.search(line).group(1)
            else:
                current["constants"].append((m.group(2), m.group(1)))
        elif (m := CONSTRUCTOR.match(line)) and m.group(1) == current["name"]:
            parameters = [p.strip() for p in m.group(2).split(",") if p.strip()]
            current["constructors"].append([p.rsplit(None, 1)[0].replace(" ", "") for p in parameters])
        elif m := PROPERTY.match(line):
            current["fields"].append((m.group(2), m.group(1).replace(" ", "")))
    return namespace, usings, classes


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--folder", help="a ROS# working tree")
    parser.add_argument("--git", help="a ROS# git repository (bare or not)")
    parser.add_argument("--commit", default="master")
    options = parser.parse_args()
    if not (options.folder or options.git):
        parser.error("give --folder or --git")
    source = Source(options.folder, options.git, options.commit)

    rows = []
    for dialect, ros2 in (("ros1", False), ("ros2", True)):
        # ROS#'s action bases, as the compiler sees them in this dialect.
        bases = {}
        for path in source.files(BASE_MESSAGES):
            if path.endswith(".cs"):
                namespace, usings, classes = parse(source.read(path), ros2)
                for c in classes:
                    if c["name"] in WRAPPER_BASES:
                        bases[c["name"]] = (namespace, usings, c)

        parsed = []
        for path in sorted(source.files(f"{MESSAGE_TYPES}/{dialect.upper()}")):
            if path.endswith(".cs"):
                namespace, usings, classes = parse(source.read(path), ros2)
                for c in classes:
                    parsed.append((path, namespace, usings, c))
        known = {f"{ns}.{c['name']}" for _, ns, _, c in parsed}

        def resolve(type_name, namespace, usings, substitutions):
            array = type_name.endswith("[]")
            element = type_name[:-2] if array else type_name
            if element in substitutions:
                resolved = substitutions[element]
            elif element in PRIMITIVES:
                resolved = element
            elif element in KEYWORDS:
                resolved = KEYWORDS[element]
            else:
                candidates = [f"{space}.{element}" for space in [namespace] + usings if f"{space}.{element}" in known]
                if not candidates and "." in element:
                    candidates = [name for name in known if name.endswith("." + element)]
                if len(candidates) < 1:
                    sys.exit(f"cannot resolve {type_name} in {namespace}")
                resolved = candidates[0]
            return resolved + ("[]" if array else "")

        for path, namespace, usings, c in parsed:
            fields = []
            if c["base"] in bases:
                base_namespace, base_usings, base = bases[c["base"]]
                arguments = [resolve(a, namespace, usings, {}) for a in c["args"]]
                substitutions = dict(zip(base["params"], arguments))
                fields += [(n, resolve(t, base_namespace, base_usings, substitutions)) for n, t in base["fields"]]
            elif c["base"] != "Message":
                sys.exit(f"{path}: unexpected base {c['base']}")
            fields += [(n, resolve(t, namespace, usings, {})) for n, t in c["fields"]]
            constants = [(n, resolve(t, namespace, usings, {})) for n, t in c["constants"]]
            constructors = ["(" + ",".join(resolve(t, namespace, usings, {}) for t in parameters) + ")"
                            for parameters in c["constructors"]]
            rows.append((dialect, namespace, c["name"], c["ros"] or "",
                         ";".join(f"{n}:{t}" for n, t in fields),
                         ";".join(f"{n}:{t}" for n, t in constants),
                         ";".join(constructors),
                         path))

    out = sys.stdout
    out.write(f"# ROS# (siemens/ros-sharp) {source.revision()}: {len(rows)} message classes. Written by extract-message-classes.py.\n")
    out.write("dialect\tnamespace\tclass\tros_message_name\tfields\tconstants\tconstructors\tpath\n")
    for row in rows:
        out.write("\t".join(row) + "\n")


if __name__ == "__main__":
    main()
