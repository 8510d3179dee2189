# Who may write which keys under langmap/<robot>/ once access control is on
# (`--user`, `--password-file`, `--credentials`; see README "Access control").
# Every authenticated peer may read (subscribe, query, liveliness); only the users
# listed may put on a key. A user in the credentials file with no entry here can
# connect and read but write nothing. Every peer enforces this on what it receives.
writers:
  command: [operator, follow, console]   # console: the browser console writes commands and answers, nothing else
  language/parse: [language]
  annotations: [language]
  observations: [robot]
  map/distribution: [mapper]
  map/compact: [mapper]
  policy/action: [policy]
  policy/costmap: [policy]
  question: [policy]
  answer: [operator, follow, console]    # a person (langmap say --answer, the console's buttons) or the simulated one (langmap oracle)
  status: [operator, follow, language, mapper, policy, robot]
  errors: [language, mapper, policy, robot]
