site_name: AUVSIM
site_description: Hull design, hydrodynamic derivatives and 6-DOF maneuvering of torpedo-shaped AUVs
docs_dir: docs
site_dir: build/site
strict: true
theme:
  name: material
  features:
    - navigation.sections
    - content.code.copy
  palette:
    - scheme: default
      primary: indigo
markdown_extensions:
  - tables
  - admonition
  - toc:
      permalink: true
plugins:
  - search
  - mkdocstrings:
      handlers:
        python:
          paths: ["."]
          options:
            docstring_style: numpy
            show_source: false
            show_root_heading: true
            members_order: source
nav:
  - Home: index.md
  - User guide:
      - Hulls: hulls.md
      - Hydrodynamic derivatives: derivatives.md
      - Simulation: simulation.md
      - Design exploration: exploration.md
      - Exports to other simulators: exports.md
      - The web service: service.md
      - Design exploration through the service: exploration-service.md
      - The browser GUI: gui.md
      - Deployment: deployment.md
      - Running a cluster: cluster.md
      - "Dask: the work on a cluster": cluster-dask.md
  - Physics and validation:
      - The models and their switches: physics.md
      - Stability of the straight run: stability.md
      - 3-D added mass (BEM): bem.md
      - "Validation: against captive-model data": validation.md
      - "Uncertainty: every metric with its interval": uncertainty.md
      - Pirajuba, paper Table 6: pirajuba.md
      - The paper's errata: errata.md
  - Performance: performance.md
  - Architecture: architecture.md
  - The job machine: job-machine.md
  - Development: development.md
  - API reference: reference.md
  - References: bibliography.md

# a link to a heading that does not exist is a warning, so `--strict` fails on it
validation:
  anchors: warn
