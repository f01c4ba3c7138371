format: jb-book
root: book/intro
parts:
  - caption: The paper, step by step
    chapters:
      - file: book/formulation
      - file: book/identities
        sections:
          - file: book/appendix
      - file: book/zero-order
      - file: book/first-order
  - caption: Beyond the paper
    chapters:
      - file: book/joints
      - file: book/verification
      - file: book/thin-layer
      - file: book/tangential
      - file: book/creep
  - caption: Reference
    chapters:
      - file: book/errata
      - file: book/equations
      - file: book/notation
      - file: book/gallery
      - file: book/bibliography
  - caption: Teaching
    chapters:
      - file: book/course
