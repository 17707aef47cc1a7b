# pkm::fem — see DESIGN notes in docs/architecture.md
