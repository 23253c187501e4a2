#!/usr/bin/env python3
"""The geometry core's layering, checked on its sources.

usage: layering_test.py CORE_DIR CORE_LAYERS_TXT

CORE_LAYERS_TXT is written by CMake (cmake/ClawplanInstall.cmake): one line
"concept:dep,dep" per core library, the concepts it links. Fails when
- any core file includes a gRPC, protobuf, spdlog, PCL, or project header
  from outside the core (server/, cli/, robot/, api/, grasp/...);
- a concept's file includes another concept's header without declaring it;
- a public header (core/include/clawplan) includes an internal header.
"""
import pathlib
import re
import sys

FORBIDDEN = re.compile(r'^(grpc|grpcpp|google/protobuf|spdlog|pcl|api/|server/|cli/|robot/|'
                       r'flags/|grasp/|clawplan/client/)')
INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]([^">]+)[">]', re.M)
# Headers at the top of clawplan/ and the concept they belong to.
TOP_LEVEL = {'status.h': 'base', 'units.h': 'base', 'number_text.h': 'base',
             'point_patch.h': 'patch', 'points_view.h': 'patch', 'finite_points.h': 'patch'}


def concept_of_include(path, concepts):
    """The concept a project include names, or None for a system header."""
    if path.startswith('clawplan/'):
        rest = path[len('clawplan/'):]
        if '/' not in rest:
            return TOP_LEVEL.get(rest, '?')
        head = rest.split('/')[0]
        if rest == 'claw/claw_model_json.h':
            return 'claw_json'
        return head
    head = path.split('/')[0]
    if '/' in path and head in concepts:
        return head  # an internal header, core/<concept>/x.h
    return None


def main():
    core = pathlib.Path(sys.argv[1])
    layers = {}
    for line in pathlib.Path(sys.argv[2]).read_text().split():
        concept, _, deps = line.partition(':')
        layers[concept] = set(d for d in deps.split(',') if d)
    # Transitive closure: a concept may include what its dependencies may.
    closure = {}
    def reach(c, seen=()):
        if c in closure:
            return closure[c]
        out = set(layers.get(c, ()))
        for d in list(out):
            out |= reach(d)
        closure[c] = out
        return out
    for c in layers:
        reach(c)

    source_dirs = {'base': 'base', 'patch': 'patch', 'claw_json': 'claw'}
    errors = []
    checked = 0
    for path in sorted(core.rglob('*')):
        if path.suffix not in ('.h', '.cc'):
            continue
        rel = path.relative_to(core)
        text = path.read_text()
        if rel.parts[0] == 'include':
            sub = rel.parts[2] if len(rel.parts) > 3 else None
            owner = sub if sub else TOP_LEVEL.get(rel.parts[-1], '?')
            if rel.as_posix().endswith('claw/claw_model_json.h'):
                owner = 'claw_json'
        else:
            owner = rel.parts[0]
            if rel.name == 'claw_model_json.cc':
                owner = 'claw_json'
        checked += 1
        for inc in INCLUDE.findall(text):
            if FORBIDDEN.match(inc):
                errors.append(f'{rel}: includes "{inc}" (not allowed in the core)')
                continue
            target = concept_of_include(inc, layers)
            if target is None:
                continue
            if rel.parts[0] == 'include' and not inc.startswith('clawplan/'):
                errors.append(f'{rel}: public header includes internal "{inc}"')
            if target == owner:
                continue
            if target not in closure.get(owner, set()):
                errors.append(f'{rel}: concept {owner} includes "{inc}" of {target}, '
                              f'which it does not declare (core/CMakeLists.txt)')
    for e in errors:
        print(e)
    print(f'core_layering: {checked} files, {len(layers)} concepts, {len(errors)} violations')
    return 1 if errors or checked == 0 else 0


if __name__ == '__main__':
    sys.exit(main())
