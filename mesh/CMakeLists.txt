# pkm::mesh — see DESIGN notes in docs/architecture.md
