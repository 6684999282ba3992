# pre-commit hooks of smtbt (https://pre-commit.com/#new-hooks): each runs on the BT.CPP tree
# files (.xml) a commit changes, every file under the mission `smtbt init FILE.xml` writes;
# a violation, a finding or a file that is not a tree fails the commit. In a repository
# whose other XML files are not trees (a ROS package.xml, launch files), narrow `files:` in
# your .pre-commit-config.yaml, e.g. `files: ^behavior_trees/.*\.xml$`.
- id: smtbt-lint
  name: smtbt lint (Behavior Tree defects)
  description: unreachable nodes, actions never ticked, nodes that never succeed, livelocks, ...
  entry: smtbt lint
  language: python
  files: \.xml$
  types: [file]
  pass_filenames: true
  require_serial: false
- id: smtbt-check
  name: smtbt check (the tree keeps completing)
  description: verify each tree against the spec of its inferred mission (add `args` such as --spec @never-fails)
  entry: smtbt check
  language: python
  files: \.xml$
  types: [file]
  pass_filenames: true
  require_serial: false
