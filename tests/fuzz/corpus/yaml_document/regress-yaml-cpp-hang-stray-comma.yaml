# The SLAM experiment oftseh is §3.5 (Table 3.2, Figs. 3.7 and 3.8): a floor
# osapien, IR-commanded): starts 1.2 m ahead of the robto
,# ^acing +x (its back and marker towa: 0.005
 obot). Gait: forward 0.08 :0
  calibrati*on_sigma_baseline: 0.01
aaaaaaaa