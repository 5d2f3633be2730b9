#!/usr/bin/env python3
"""Regenerates the section "Every source file" of docs/architecture.md: one row per
source file of every crate and of python/src, with the first sentence of its module docs.
Run from the repository root: python3 scripts/architecture_index.py"""
import os,re,glob
roots=sorted(glob.glob('crates/*/src'))+['python/src']
out=["","## Every source file","","Each file of every crate, with the first line of its module docs. A test",
"(`crates/bearing-vibration/tests/architecture.rs`) fails when a source file is missing",
"here, so a new module comes with its line on this page.",""]
missing=[]
for r in roots:
    crate=r.split('/')[1] if r.startswith('crates') else 'python (bearing-vibration-py)'
    out.append("### "+crate)
    out.append("")
    out.append("| file | what it holds |")
    out.append("|---|---|")
    files=sorted(glob.glob(r+'/**/*.rs',recursive=True))
    for f in files:
        txt=open(f).read().splitlines()
        doc=[]
        for l in txt:
            l2=l.strip()
            if l2.startswith('#!['): continue
            if l2.startswith('//!'):
                d=l2[3:].strip()
                if d.startswith('#'): d=d.lstrip('#').strip()
                if not d and doc: break
                if d: doc.append(d)
                continue
            if doc: break
        desc=' '.join(doc)
        m=re.search(r'^(.{40,}?[.:])(\s|$)',desc)
        if m: desc=m.group(1)
        if len(desc)>200: desc=desc[:desc.rfind(' ',0,197)]+' …'
        if not desc: missing.append(f)
        desc=re.sub(r'\[(`[^`]*`)\](\([^)]*\))?',r'\1',desc)
        desc=re.sub(r'\(e\.g\.$','',desc).rstrip()
        if desc.endswith(':'): desc=desc[:-1]+' …'
        desc=desc.replace('|','\\|')
        out.append("| `"+f+"` | "+desc+" |")
    out.append("")
s=open('docs/architecture.md').read()
if "## Every source file" in s: s=s[:s.index("\n## Every source file")]
s=s.rstrip()+"\n"+"\n".join(out)
open('docs/architecture.md','w').write(s)
print("no docs:",missing)
