// stage: select
