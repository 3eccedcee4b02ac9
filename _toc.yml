# Table of contents (Jupyter Book 1.x, sphinx-external-toc).
# Only the files listed here are built (only_build_toc_files: true).
format: jb-book
root: book/intro
parts:
  - caption: Before you start
    chapters:
      - file: book/prerequisites
  - caption: Geometric mechanics on SE(2)
    chapters:
      - file: book/manifolds
      - file: book/se2_actions
      - file: book/velocities_exp
      - file: book/lifted_actions
      - file: book/adjoint
  - caption: The kinematic snake
    chapters:
      - file: book/snake_frames
      - file: book/snake_connection
      - file: book/nonholonomy
      - file: book/snake_gaits
      - file: book/snake_motion
      - file: book/beyond_paper
      - file: book/coordinate_choice
      - file: book/gait_design
      - file: book/longer_snakes
  - caption: Reference
    chapters:
      - file: book/using_geomech
      - file: book/notation
      - file: book/api/index
        sections:
          - file: book/api/se2
          - file: book/api/velocities
          - file: book/api/integrators
          - file: book/api/locomotion
          - file: book/api/symbolic
          - file: book/api/validation
          - file: book/api/drawing
          - file: book/api/manifolds
          - file: book/api/book_paper
          - file: book/api/book_chapters
          - file: book/api/book_demos
  - caption: Appendices
    chapters:
      - file: book/appendix_errata
      - file: book/computational_notes
      - file: book/bibliography
